#!/usr/bin/env bash
# The main job: the paper's experiment on this machine, a master and one worker per core over
# ipc, results in runs/<controller>-seed<N>/. Ctrl-C stops cleanly; run it again to resume.
#   deploy/local/run.sh [--controller decoupled|global|contralateral|monolithic] [--seed N] [--workers N] [--out DIR]
#                       [-- further bipedevo-master flags]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
controller=decoupled seed=1 workers=$(nproc) out=""
while [ $# -gt 0 ]; do
  case $1 in
    --controller) controller=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --workers) workers=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --) shift; break ;;
    -h|--help) sed -n 2,5p "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
out=${out:-$top/runs/$controller-seed$seed}
bash "$top/tools/build.sh" >/dev/null
source "$top/deploy/launch.sh"

endpoint="ipc://$out/workers.ipc"
echo "run.sh: master + $workers workers; progress: build/tools/bipedevo-status --connect ipc://$out/status.ipc"
launch_run "$top/build/master/bipedevo-master" "$top/build/worker/bipedevo-worker" "$workers" "$endpoint" \
  "$endpoint" "$out" -- --controller "$controller" --seed "$seed" --status-bind "ipc://$out/status.ipc" "$@"
echo "run.sh: results in $out (stats.csv, best.json, generations/)"
