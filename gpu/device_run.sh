#!/usr/bin/env bash
# Runs on the device machine from the carried folder: machine facts, the CUDA tests, then the
# blocking benchmark; everything is also written under $OUT. Usage (device tool, repo root):
#   bash .devcarry/device_run.sh [bench args...]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
export LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
out=${OUT:-/tmp/out}
mkdir -p "$out"
{
  nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.sm,clocks.max.sm --format=csv
  ldd --version | head -1
  nproc
} 2>&1 | tee "$out/machine.txt"
"$here/bin/test_gpu" --success=false 2>&1 | tee "$out/test_gpu.log"
test_rc=${PIPESTATUS[0]}
echo "test_gpu exit code: $test_rc"
if [ -x "$here/bin/gpu_blocking_bench" ]; then
  "$here/bin/gpu_blocking_bench" "$@" 2>&1 | tee "$out/bench.md"
  echo "bench exit code: ${PIPESTATUS[0]}"
fi
exit "$test_rc"
