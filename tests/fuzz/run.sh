#!/usr/bin/env bash
# Builds the reader fuzz targets (clang + libFuzzer, in build-fuzz/) and runs each for SECONDS on
# its corpus, build-fuzz/corpus/<target>, which starts from the seeds below and keeps what the
# runs add. Any crash, leak, sanitizer report or escaped exception fails the script; the input is
# kept as build-fuzz/crashes/<target>-... (turn it into a regression file in tests/data/fuzz_regressions).
# Usage: tests/fuzz/run.sh [SECONDS] [TARGET...]            a timed run of each (the long form)
#        DISMANTLE_FUZZ_RUNS=N tests/fuzz/run.sh 0 [TARGET...]  N inputs each from a fixed seed (CI)
# The timed form works in fork mode and goes on past timeouts and out-of-memory inputs (kept as
# build-fuzz/crashes/<target>-timeout-...; tests/fuzz/README.md says which are known); a crash stops it.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-5}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(obj inventor gltf step static_info reader_result settings)
build=${DISMANTLE_FUZZ_BUILD:-build-fuzz}

# DISMANTLE_FUZZ_OPT=-O0 (CI) compiles a third faster; -O1 (the default) runs the inputs faster.
CC=clang CXX=clang++ cmake -S . -B "$build" -DDISMANTLE_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDISMANTLE_FUZZ_OPT="${DISMANTLE_FUZZ_OPT:--O1}" >/dev/null
cmake --build "$build" -j"$(nproc)" -- --no-print-directory | grep -v "^\[" || true
[ -x "$build/tests/fuzz/fuzz_settings" ] || { echo "fuzz: build failed" >&2; exit 1; }

# Seeds: the files our tests and samples already read (small OBJ samples keep mutations quick).
seeds() {
  local r=tests/data/fuzz_regressions
  case $1 in
    obj) find samples -name '*.obj' -size -64k; find $r -name '*.obj' ;;
    inventor) find tests/data/iv_* tests/fuzz/seeds/inventor $r -name '*.iv' -o -name '*.wrl' ;;
    gltf) find tests/data -name '*.glb' -size -200k; find $r -name '*.gl*' ;;
    step) find tests/fuzz/seeds/step $r -name '*.stp' ;;  # small: OCCT takes seconds on AS1's 440 KB
    static_info) find tests/fuzz/seeds/static_info $r -name '*.dstat' ;;
    reader_result) find tests/fuzz/seeds/reader_result -name '*.bin' ;;  # what dismantle-read wrote
    settings) find tests/fuzz/seeds/settings -name '*.json' ;;
  esac
}

mkdir -p "$build/crashes"
for t in "${targets[@]}"; do
  corpus=$build/corpus/$t
  mkdir -p "$corpus"
  seeds "$t" | while read -r f; do cp -n "$f" "$corpus/" 2>/dev/null || true; done
  log=$build/fuzz_$t.log
  start=$(date +%s)
  extra=()
  [ "$t" = step ] && extra=(-max_len=32768)
  if [ -n "${DISMANTLE_FUZZ_RUNS:-}" ]; then
    runs=$DISMANTLE_FUZZ_RUNS
    [ "$t" = step ] && runs=$((runs / 4))  # Open CASCADE takes ~0.1 s an input
    extra+=(-runs="$runs" -seed=1)  # deterministic: the same inputs every time
  else
    extra+=(-max_total_time="$seconds" -fork=1 -ignore_timeouts=1 -ignore_ooms=1)
  fi
  if ! "$build/tests/fuzz/fuzz_$t" -timeout=60 -rss_limit_mb=2560 "${extra[@]}" \
      -artifact_prefix="$build/crashes/$t-" -print_final_stats=1 "$corpus" >"$log" 2>&1; then
    tail -40 "$log" >&2
    echo "fuzz_$t: FAILED (input kept under $build/crashes/)" >&2
    exit 1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#')
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
  echo "fuzz_$t: ${runs:-0} inputs in $(( $(date +%s) - start )) s, coverage ${cov} edges, corpus $(ls "$corpus" | wc -l) files, no crash"
done
