#!/usr/bin/env bash
# docs/MODEL.md's pictures of the task's terrains: the decoupled headline walker of seed 1 evaluated
# on each terrain (docs/MODEL.md, "The task"), its replay posed at step 401 in headless Chromium.
#   bash tools/terrain_pictures.sh [OUT_DIR (default docs/images)]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=$(realpath -m "${1:-$top/docs/images}")
walker=$top/data/reproduction/steps5000-push40worst2resampled-decoupled-seed1/best.json
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
while read -r name flags; do
  # shellcheck disable=SC2086
  "$top/build/worker/bipedevo-worker" --eval "$walker" --steps 1500 $flags --replay "$tmp/terrain-$name.html" 2>/dev/null |
    python3 -c 'import json, sys; d = json.load(sys.stdin); print(sys.argv[1], round(d["fitness"], 3), "ul,", d["stop"], "at", d["steps"])' "$name"
done <<'TERRAINS'
slope --terrain slope --slope-deg 2
bumps --terrain bumps --bump-height-ul 0.1
steps --terrain steps --step-height-ul 0.04
bars --terrain bars --bar-height-ul 0.008
TERRAINS
node "$top/tools/replay_stills.mjs" "$out" 400 "$tmp"/terrain-{slope,bumps,steps,bars}.html
echo "terrain pictures: $out/terrain-{slope,bumps,steps,bars}.png"
