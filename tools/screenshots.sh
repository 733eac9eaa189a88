#!/usr/bin/env bash
# The README's pictures of the dashboard and the replay, from a real run: a master with two
# workers and the dashboard, photographed in headless Chromium once the run is far enough along.
#   bash tools/screenshots.sh [OUT_DIR (default docs/images)] [GENERATIONS (default 60)]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=$(realpath -m "${1:-$top/docs/images}") generations=${2:-60}
bash "$top/tools/build.sh" >/dev/null
b=$top/build tmp=$(mktemp -d) pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
mkdir -p "$out"
for _ in 1 2; do "$b/worker/bipedevo-worker" --connect "ipc://$tmp/workers.ipc" --log-level warn & pids+=($!); done
"$b/master/bipedevo-master" --seed 1 --generations 300 --bind "ipc://$tmp/workers.ipc" --status-bind "ipc://$tmp/status.ipc" \
  --out "$tmp/run" --log-level warn & pids+=($!)
"$b/dashboard/bipedevo-dashboard" --connect "ipc://$tmp/status.ipc" --run "$tmp/run" --http-bind 127.0.0.1:0 \
  >"$tmp/dashboard.log" 2>&1 & pids+=($!)
for _ in $(seq 1 100); do grep -q "dashboard of" "$tmp/dashboard.log" && break; sleep 0.1; done
url=$(grep -o "http://127.0.0.1:[0-9]*/" "$tmp/dashboard.log")
node "$top/tools/screenshots.mjs" "$url" "$out" "$generations"
echo "screenshots: $out/dashboard.png, $out/dashboard-replay.png"
