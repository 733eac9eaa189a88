#!/usr/bin/env bash
# The main job: the paper's experiment on this machine, a master and one worker per core over
# ipc, results in runs/<controller>-seed<N>/. Ctrl-C stops cleanly; run it again to resume.
#   deploy/local/run.sh [--controller decoupled|global|contralateral|monolithic] [--seed N] [--workers N] [--out DIR]
#                       [--dashboard [--dashboard-port P]] [-- further bipedevo-master flags]
# --dashboard: also serve the live dashboard on http://127.0.0.1:P/ (default 8080) while it runs.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
controller=decoupled seed=1 workers=$(nproc) out="" dashboard=0 dashboard_port=8080
while [ $# -gt 0 ]; do
  case $1 in
    --controller) controller=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --workers) workers=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --dashboard) dashboard=1; shift ;;
    --dashboard-port) dashboard_port=$2; shift 2 ;;
    --) shift; break ;;
    -h|--help) sed -n 2,6p "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
out=${out:-$top/runs/$controller-seed$seed}
bash "$top/tools/build.sh" --main
source "$top/deploy/launch.sh"

endpoint="ipc://$out/workers.ipc"
mkdir -p "$out"
if [ "$dashboard" = 1 ]; then
  "$top/build/dashboard/bipedevo-dashboard" --connect "ipc://$out/status.ipc" --http-bind "127.0.0.1:$dashboard_port" \
    --log-level warn &
  dashboard_pid=$!
  trap 'kill "$dashboard_pid" 2>/dev/null || true' EXIT
  echo "run.sh: dashboard on http://127.0.0.1:$dashboard_port/"
fi
echo "run.sh: master + $workers workers; progress: build/tools/bipedevo-status --connect ipc://$out/status.ipc"
launch_run "$top/build/master/bipedevo-master" "$top/build/worker/bipedevo-worker" "$workers" "$endpoint" \
  "$endpoint" "$out" -- --controller "$controller" --seed "$seed" --status-bind "ipc://$out/status.ipc" "$@"
echo "run.sh: results in $out (stats.csv, best.json, generations/)"
