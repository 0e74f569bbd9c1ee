#!/usr/bin/env bash
# Issue 2 "Speed": times `emotionize INPUT -o DIR --emotion neutral` (BVH -> glB: read, map,
# segment, the identity profile, write one .glb with its body mesh) against bench/bvh_parse_baseline
# (parse the motion numbers, write raw floats) on the longest shared BVH (most frames x joints,
# End Sites counted as joints), in the same run, and prints the ratio of the median times and
# the conversion's frames*joints per second. Exits 1 when the ratio of the median wall times
# exceeds THRESHOLD (the CPU-time ratio is printed alongside, for busy machines).
#
# Usage: bench/convert_vs_baseline.sh [THRESHOLD]      (default 2.0)
# Environment: BUILD_DIR (default: build/ in the checkout) must hold emotionize and
# bench/bvh_parse_baseline, e.g.
#   cmake -S . -B build && cmake --build build --target emotionize bvh_parse_baseline
# SHARED_DATA (default: ../shared/data beside the checkout); RUNS (default 15);
# CONVERT_ARGS (default "--emotion neutral"; set it empty to time the default emotions).
# Uses hyperfine when installed, otherwise runs each command RUNS times and takes the median.
set -euo pipefail

threshold="${1:-2.0}"
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$repo/build}"
shared="${SHARED_DATA:-$repo/../shared/data}"
runs="${RUNS:-15}"
read -r -a convert_args <<< "${CONVERT_ARGS---emotion neutral}"
emotionize="$build/emotionize"
baseline="$build/bench/bvh_parse_baseline"

for tool in "$emotionize" "$baseline"; do
  if [[ ! -x "$tool" ]]; then
    echo "error: $tool not found; build it: cmake --build $build --target emotionize bvh_parse_baseline" >&2
    exit 2
  fi
done
if ! awk -v t="$threshold" 'BEGIN { exit !(t + 0 > 0) }'; then
  echo "error: threshold '$threshold' is not a positive number" >&2
  exit 2
fi

# The longest clip: frames x joints, read from each file's header.
input=""
best=0
while IFS= read -r -d '' file; do
  size=$(awk '/^[ \t]*(ROOT|JOINT|End)[ \t]/ { joints++ }
              /^[ \t]*Frames:/ { print $2 * joints; exit }' "$file" | tr -d '\r')
  if [[ -n "$size" ]] && (( size > best )); then
    best=$size
    input=$file
  fi
done < <(find "$shared/bvh" "$shared/bandai-namco" -name '*.bvh' -print0 2>/dev/null)
if [[ -z "$input" ]]; then
  echo "error: no BVH files under $shared/bvh or $shared/bandai-namco" >&2
  exit 2
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
baseline_cmd=("$baseline" "$input" "$work/baseline.raw")
convert_cmd=("$emotionize" "$input" -o "$work/out" "${convert_args[@]}")

# Both must work before timing means anything.
"${baseline_cmd[@]}" > /dev/null
"${convert_cmd[@]}" > "$work/convert.log" 2>&1 || {
  echo "error: conversion failed:" >&2
  cat "$work/convert.log" >&2
  exit 2
}

median_of_runs() { # command... -> median wall time in seconds
  local times=()
  for ((i = 0; i < runs; i++)); do
    local start end
    start=$(date +%s.%N)
    "$@" > /dev/null 2>&1
    end=$(date +%s.%N)
    times+=("$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')")
  done
  printf '%s\n' "${times[@]}" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

if command -v hyperfine > /dev/null && command -v jq > /dev/null; then
  quote() { printf '%q ' "$@"; }
  hyperfine -N --style basic --warmup 3 --runs "$runs" --export-json "$work/times.json" \
    --command-name baseline "$(quote "${baseline_cmd[@]}")" \
    --command-name convert "$(quote "${convert_cmd[@]}")" > "$work/hyperfine.log"
  t_base=$(jq '.results[] | select(.command == "baseline") | .median' "$work/times.json")
  t_conv=$(jq '.results[] | select(.command == "convert") | .median' "$work/times.json")
  # CPU time (user + system, mean) too: steadier than wall time on a busy machine.
  cpu_base=$(jq '.results[] | select(.command == "baseline") | .user + .system' "$work/times.json")
  cpu_conv=$(jq '.results[] | select(.command == "convert") | .user + .system' "$work/times.json")
else
  t_base=$(median_of_runs "${baseline_cmd[@]}")
  t_conv=$(median_of_runs "${convert_cmd[@]}")
fi

awk -v file="$input" -v cmd="${convert_cmd[*]}" -v fj="$best" -v tb="$t_base" -v tc="$t_conv" \
  -v cb="${cpu_base:-0}" -v cc="${cpu_conv:-0}" -v limit="$threshold" 'BEGIN {
  ratio = tc / tb
  printf "input:      %s (%d frames x joints)\n", file, fj
  printf "command:    %s\n", cmd
  printf "baseline:   %.2f ms (median)\n", tb * 1000
  printf "convert:    %.2f ms (median)\n", tc * 1000
  if (cb > 0) {
    printf "cpu time:   baseline %.2f ms, convert %.2f ms (user + system, mean): ratio %.2f\n", cb * 1000, cc * 1000, cc / cb
  }
  printf "throughput: %.0f frames*joints/s converted\n", fj / tc
  printf "ratio:      %.2f (limit %.2f): %s\n", ratio, limit, (ratio <= limit) ? "ok" : "TOO SLOW"
  exit (ratio <= limit) ? 0 : 1
}'
