#!/usr/bin/env bash
# Submits deploy/slurm/bipedevo.sbatch: one run, NODES x WORKERS_PER_NODE worker steps.
#   deploy/slurm/submit.sh --out DIR [--nodes N] [--workers-per-node N] [--threads N]
#                          [--time HH:MM:SS] [--port P] [--partition P] [--curve-dir DIR]
#                          [-- master flags]
# Prints the job id. Resubmitting with the same --out resumes the run.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
out="" nodes=1 per_node=$(nproc) threads=1 time_limit="" port=5555 partition="" curve_dir=""
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --nodes) nodes=$2; shift 2 ;;
    --workers-per-node) per_node=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --time) time_limit=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --partition) partition=$2; shift 2 ;;
    --curve-dir) curve_dir=$(cd "$2" && pwd); shift 2 ;;
    --) shift; break ;;
    -h|--help) sed -n 2,5p "$0"; exit 0 ;;
    *) echo "submit.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "$out" ] || { echo "submit.sh: --out DIR is required (a folder every node can write)" >&2; exit 2; }
# Workers x threads per node against the CPUs a node of the partition has (sbatch's own refusal
# does not say which).
cpus=$(sinfo -h ${partition:+-p "$partition"} -o '%c' 2>/dev/null | tr -d '+' | sort -n | tail -1)
if [ -n "$cpus" ] && [ $((per_node * threads)) -gt "$cpus" ]; then
  echo "submit.sh: $per_node workers x $threads threads per node need $((per_node * threads)) CPUs per node; the nodes here have at most $cpus" >&2
  exit 2
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)
args=(--parsable --nodes "$nodes" --ntasks $((nodes * per_node)) --cpus-per-task "$threads"
      --output "$out/slurm-%j.out" --chdir "$top")
[ -n "$time_limit" ] && args+=(--time "$time_limit")
[ -n "$partition" ] && args+=(--partition "$partition")
BIPEDEVO_OUT=$out BIPEDEVO_PORT=$port BIPEDEVO_TOP=$top BIPEDEVO_THREADS=$threads BIPEDEVO_CURVE_DIR=$curve_dir \
  sbatch "${args[@]}" --export=ALL "$top/deploy/slurm/bipedevo.sbatch" "$@"
