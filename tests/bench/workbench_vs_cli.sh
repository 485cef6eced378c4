#!/usr/bin/env bash
# Issue 11: preprocessing in the workbench's background takes at most 1.2x the command line's
# wall time on the same machine. Prints a Markdown row per model: median of RUNS runs of
#   cli        dismantle preprocess MODEL -o X.dsi --quiet        (wall)
#   workbench  dismantle --headless --script (open; preprocess)   (the task's own seconds, and the
#              whole run's wall time including start-up, loading and the first frames)
#   window     the same script in a window under Xvfb, when xvfb-run is there
# each from an empty static-information cache. Usage (repo root, after a build):
#   tests/bench/workbench_vs_cli.sh [build-dir] MODEL...   (RUNS=3 by default)
set -euo pipefail
build=build
if [ -d "${1:-}" ]; then build=$1; shift; fi
exe="$build/dismantle"
runs=${RUNS:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
now() { date +%s.%N; }
echo "| model | CLI wall s | workbench task s | workbench wall s | ratio task/CLI | window (Xvfb) task s |"
echo "|---|---|---|---|---|---|"
for model in "$@"; do
  cli=() task=() whole=() win=()
  for ((i = 0; i < runs; i++)); do
    t0=$(now)
    "$exe" preprocess "$model" -o "$tmp/m.dsi" --quiet >/dev/null 2>&1
    cli+=("$(awk "BEGIN{print $(now) - $t0}")")
    rm -rf "$tmp/cache" && mkdir -p "$tmp/cache"
    printf 'autopreprocess off\nopen %s\npreprocess\ndump-state %s\nquit\n' "$model" "$tmp/state.json" > "$tmp/s.txt"
    t0=$(now)
    XDG_CONFIG_HOME="$tmp/cache" XDG_CACHE_HOME="$tmp/cache" "$exe" --headless --script "$tmp/s.txt" >/dev/null 2>&1
    whole+=("$(awk "BEGIN{print $(now) - $t0}")")
    task+=("$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['preprocess_seconds'])" "$tmp/state.json")")
    if command -v xvfb-run >/dev/null; then
      rm -rf "$tmp/cache" && mkdir -p "$tmp/cache"
      XDG_CONFIG_HOME="$tmp/cache" XDG_CACHE_HOME="$tmp/cache" xvfb-run -a -s "-screen 0 1600x1000x24" \
        "$exe" --script "$tmp/s.txt" >/dev/null 2>&1
      win+=("$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['preprocess_seconds'])" "$tmp/state.json")")
    fi
  done
  c=$(printf '%s\n' "${cli[@]}" | median)
  t=$(printf '%s\n' "${task[@]}" | median)
  w=$(printf '%s\n' "${whole[@]}" | median)
  x=$( ((${#win[@]})) && printf '%s\n' "${win[@]}" | median || echo "-")
  printf '| %s | %.2f | %.2f | %.2f | %.2f | %s |\n' "$(basename "$model")" "$c" "$t" "$w" "$(awk "BEGIN{print $t / $c}")" "$x"
done
