#!/usr/bin/env bash
# Splits one emotionize batch over parallel workers with GNU parallel and --shard K/N: each
# worker converts a deterministic slice of the sorted input list, so no coordination is needed
# and the union of the slices is exactly the whole batch. The same pattern works across hosts
# (add --sshlogin host1,host2 to parallel, with the inputs and OUT_DIR on a shared file system)
# and in job arrays (Slurm: --shard $((SLURM_ARRAY_TASK_ID+1))/$SLURM_ARRAY_TASK_COUNT;
# Kubernetes indexed jobs: --shard $((JOB_COMPLETION_INDEX+1))/N).
#
#   scripts/gnu-parallel-example.sh OUT_DIR INPUT... [-- EMOTIONIZE_OPTIONS...]
#
# Environment: SHARDS (default: number of cores), EMOTIONIZE (default: emotionize on PATH,
# else build/emotionize). Exits with the worst exit code of the shards (3 > 2 > 1 > 0).
set -euo pipefail

if [[ $# -lt 2 ]]; then
  sed -n '2,12p' "$0" >&2
  exit 1
fi
command -v parallel >/dev/null || { echo "GNU parallel is not installed" >&2; exit 1; }

root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${EMOTIONIZE:-$(command -v emotionize || echo "$root/build/emotionize")}"
shards="${SHARDS:-$(nproc)}"
out_dir="$1"; shift
inputs=(); options=()
while [[ $# -gt 0 && "$1" != "--" ]]; do inputs+=("$1"); shift; done
[[ $# -gt 0 ]] && { shift; options=("$@"); }

joblog="$(mktemp)"
trap 'rm -f "$joblog"' EXIT
# One shard per job; each shard uses one worker thread since parallel already fills the cores.
seq 1 "$shards" | parallel --jobs "$shards" --line-buffer --tag --joblog "$joblog" \
  "$bin" "${inputs[@]}" -o "$out_dir" --jobs 1 --shard "{}/$shards" "${options[@]}" || true

# Column 7 of the job log is each shard's exit value.
worst=0
while read -r code; do
  case "$code" in
    3) worst=3 ;;
    2) [[ $worst -lt 3 ]] && worst=2 ;;
    0) ;;
    *) [[ $worst -lt 2 ]] && worst=1 ;;
  esac
done < <(awk 'NR > 1 { print $7 }' "$joblog")
exit "$worst"
