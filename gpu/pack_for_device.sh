#!/usr/bin/env bash
# Packs the CUDA test and benchmark executables, with the non-system shared libraries they need,
# into /work/main/.devcarry (git-ignored there) for the device machine, which has CUDA but none
# of our Debian libraries. Usage: gpu/pack_for_device.sh [build-dir]   (see gpu/README.md)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
dest=/work/main/.devcarry
grep -qx '/.devcarry/' /work/main/.git/info/exclude 2>/dev/null || echo '/.devcarry/' >> /work/main/.git/info/exclude
rm -rf "$dest"
mkdir -p "$dest/bin" "$dest/lib"
bins=()
# The workbench and the sample generator travel too, for the GPU render benchmark (orbit);
# dismantle-read beside dismantle, which reads Inventor and STEP files through it.
for b in "$build/tests/test_gpu" "$build/tests/gpu_blocking_bench" "$build/dismantle" "$build/dismantle-read" \
         "$build/samples/dismantle_samples_gen" "$build/tests/test_engine_blocking" \
         "$build/tests/interference_bench"; do
  [ -x "$b" ] && bins+=("$b")
done
cp "${bins[@]}" "$dest/bin/"
strip "$dest"/bin/* 2>/dev/null || true  # debug info would break the carry size limit
cp gpu/device_run.sh "$dest/"
# Every resolved library except the C runtime and the CUDA driver (the device has its own).
for b in "${bins[@]}"; do ldd "$b"; done | awk '/=> \//{print $3}' | sort -u | while read -r lib; do
  case "$(basename "$lib")" in
    libc.so*|libm.so*|libdl.so*|libpthread.so*|librt.so*|ld-linux*|libcuda.so*|libnvidia*) ;;
    *) cp -L "$lib" "$dest/lib/" ;;
  esac
done
# The libraries travel compressed (Open CASCADE alone is ~60 MB, over the carry limit of 64 MiB);
# device_run.sh unpacks them.
tar -C "$dest" -cf - lib | xz -T0 -6 > "$dest/lib.tar.xz"
rm -rf "$dest/lib"
du -sh "$dest"
