#!/usr/bin/env bash
# Runs on the device machine from the carried folder: machine facts, the CUDA tests, then the
# blocking benchmark; everything is also written under $OUT. Usage (device tool, repo root):
#   bash .devcarry/device_run.sh [bench args...]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ -f "$here/lib.tar.xz" ] && [ ! -d "$here/lib" ] && tar -C "$here" -xJf "$here/lib.tar.xz"  # pack_for_device.sh
export LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
out=${OUT:-/tmp/out}
mkdir -p "$out"
{
  nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.sm,clocks.max.sm --format=csv
  ldd --version | head -1
  nproc
} 2>&1 | tee "$out/machine.txt"
timeout "${TEST_TIMEOUT_S:-400}" "$here/bin/test_gpu" --success=false 2>&1 | tee "$out/test_gpu.log"
test_rc=${PIPESTATUS[0]}
echo "test_gpu exit code: $test_rc"
if [ -x "$here/bin/gpu_blocking_bench" ]; then
  timeout "${BENCH_TIMEOUT_S:-300}" "$here/bin/gpu_blocking_bench" "$@" 2>&1 | tee "$out/bench.md"
  echo "bench exit code: ${PIPESTATUS[0]}"
fi
# End to end: the whole preprocessing on each backend must write the same bytes (SPEC §3: results
# bit-identical between backends), for the bundled samples and the 512-part engine.
if [ -x "$here/bin/dismantle" ] && [ -x "$here/bin/dismantle_samples_gen" ]; then
  "$here/bin/dismantle_samples_gen" --engine 512 --triangles 537385 -o /tmp/engine512.obj 2>&1 | tail -1
  models="samples/press.obj samples/wheel.obj /tmp/engine512.obj tests/data/iv_vise/vise.iv
      tests/data/brep_mal_nut_rod_screw/derived/mal_assembly.obj tests/data/iv_simpleEngine/simpleEngine.iv"
  # DATA_ALL=1 adds the large real models (minutes on the dev VM's CPU backend).
  [ -n "${DATA_ALL:-}" ] && models="$models tests/data/gltf_2CylinderEngine/2CylinderEngine.gltf
      tests/data/obj_asap_beam_assembly/derived/beam_assembly_from_viz_data.glb
      tests/data/step_as1-oc-214/derived/as1-oc-214.glb"
  for model in $models; do
    [ -f "$model" ] || continue
    name=$(basename "${model%.*}")
    for backend in cpu cuda; do
      t0=$(date +%s.%N)
      # The stage lines ("preprocess: 4/5 blocking done in ...") say where the time goes.
      timeout "${PREPROCESS_TIMEOUT_S:-200}" "$here/bin/dismantle" preprocess "$model" -o "/tmp/$name.$backend.dsi" --backend "$backend" \
        2>&1 | grep -E "done in|error|wrote" | sed "s/^/$name $backend: /" | tee -a "$out/backends.txt"
      echo "$name $backend: exit ${PIPESTATUS[0]}, $(awk "BEGIN{print $(date +%s.%N) - $t0}") s wall" | tee -a "$out/backends.txt"
    done
    # The files differ in the backend they name (params.backend, backend_used) and the file name;
    # everything else, every relation included, must be the same.
    for backend in cpu cuda; do
      "$here/bin/dismantle" blocking "/tmp/$name.$backend.dsi" --json |
        sed -E 's/"file":"[^"]*"//; s/"backend(_used)?":"[^"]*"//g' > "/tmp/$name.$backend.json"
    done
    if cmp -s "/tmp/$name.cpu.json" "/tmp/$name.cuda.json"; then r=identical; else r=DIFFERENT; fi
    echo "$name: cpu and cuda blocking relations (dismantle blocking --json) $r" | tee -a "$out/backends.txt"
  done
fi

# REAL_SCALE=N: the real-part scale model of N copies of the data models
# (`dismantle_samples_gen --real-scale N`), end to end on the cuda backend, peak memory included.
if [ -n "${REAL_SCALE:-}" ] && [ -x "$here/bin/dismantle_samples_gen" ]; then
  "$here/bin/dismantle_samples_gen" --real-scale "$REAL_SCALE" --data tests/data -o "/tmp/real$REAL_SCALE.obj" | tail -1
  /usr/bin/time -v timeout "${PREPROCESS_TIMEOUT_S:-200}" "$here/bin/dismantle" preprocess "/tmp/real$REAL_SCALE.obj" \
    -o "/tmp/real$REAL_SCALE.dsi" --backend cuda 2>&1 | grep -E "done in|wrote|error|Maximum resident|Elapsed" |
    tee "$out/real_scale.txt"
fi

# The long form of the plan replay (tests/engine/blocking/plan_replay_test.cpp) on the large data
# models, which the dev VM's two cores preprocess too slowly: REPLAY_ALL=1.
if [ -n "${REPLAY_ALL:-}" ] && [ -x "$here/bin/test_engine_blocking" ]; then
  DISMANTLE_TEST_DATA_DIR="$PWD/tests/data" DISMANTLE_REPLAY_MODELS=all timeout "${REPLAY_TIMEOUT_S:-400}" \
    "$here/bin/test_engine_blocking" -tc='every plan of the data models*' 2>&1 | tee "$out/replay_all.log"
  echo "replay exit code: ${PIPESTATUS[0]}"
fi
# ... and of the relation oracle (tests/engine/blocking/relations_oracle_test.cpp): ORACLE_ALL=1.
if [ -n "${ORACLE_ALL:-}" ] && [ -x "$here/bin/test_engine_blocking" ]; then
  DISMANTLE_TEST_DATA_DIR="$PWD/tests/data" DISMANTLE_ORACLE_MODELS=all timeout "${ORACLE_TIMEOUT_S:-400}" \
    "$here/bin/test_engine_blocking" -tc='blocking relations equal exact sweeps on the small data models' 2>&1 |
    tee "$out/oracle_all.log"
  echo "oracle exit code: ${PIPESTATUS[0]}"
fi

# Interference with the original meshes before and after τ (RESULTS.md, issue 20) on the large
# data models, which take the dev VM's two cores too long: INTERFERENCE_ALL=1 (CPU, all cores).
if [ -n "${INTERFERENCE_ALL:-}" ] && [ -x "$here/bin/interference_bench" ]; then
  for model in tests/data/gltf_2CylinderEngine/2CylinderEngine.gltf \
      tests/data/obj_asap_beam_assembly/derived/beam_assembly_from_viz_data.glb; do
    for mode in "--tolerance off" ""; do
      timeout "${INTERFERENCE_TIMEOUT_S:-300}" "$here/bin/interference_bench" $mode --model "$model" 2>&1 |
        tee -a "$out/interference.md"
      echo "interference $model $mode exit code: ${PIPESTATUS[0]}" | tee -a "$out/interference.md"
    done
  done
fi

# GPU render benchmark (issue 5: "smooth at 500K triangles on a real GPU"): the workbench runs
# headless through NVIDIA's EGL device (no display there), orbiting the 512-part synthetic engine
# at the default layout, the same script as RESULTS.md's llvmpipe rows. Needs the GL loaders
# unpacked first (device README: the .gl folder).
if [ -z "${SKIP_ORBIT:-}" ] && [ -x "$here/bin/dismantle" ] && [ -x "$here/bin/dismantle_samples_gen" ]; then
  export __EGL_VENDOR_LIBRARY_FILENAMES=${__EGL_VENDOR_LIBRARY_FILENAMES:-/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json}
  [ -f /tmp/engine512.obj ] || "$here/bin/dismantle_samples_gen" --engine 512 --triangles 537385 -o /tmp/engine512.obj
  for size in "1280 800" "1920 1080"; do
    set -- $size
    printf 'autopreprocess off\nopen /tmp/engine512.obj\norbit %s %s/orbit_%sx%s.json\nscreenshot %s/orbit_%sx%s.png\nquit\n' \
      "${ORBIT_FRAMES:-240}" "$out" "$1" "$2" "$out" "$1" "$2" > /tmp/orbit.txt
    timeout 120 "$here/bin/dismantle" --headless --width "$1" --height "$2" --script /tmp/orbit.txt 2>&1 | tee -a "$out/orbit.log"
    echo "orbit ${1}x${2} exit code: ${PIPESTATUS[0]}"
  done
fi
# The CUDA tests' verdict last, where a tail of this output still shows it.
grep -E "test cases|assertions|Status" "$out/test_gpu.log" | tail -3
echo "test_gpu exit code: $test_rc"
exit "$test_rc"
