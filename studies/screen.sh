#!/usr/bin/env bash
# The pre-registered screen of the literal protocol's untested factors
# (docs/studies/preregistration-screen.md): every planned level, decoupled then global, seeds
# 201-206, one run at a time on one thread, at the lowest priority. Resumable: interrupted, the
# same command resumes the run it was in; a seed committed under data/studies/screen/ is not run
# again. Each best goes to data/studies/screen/screen-LEVEL-C-seedN/ with its stats.csv and the
# last population's distinct genotypes (population.json).
#   bash studies/screen.sh [LEVEL ...]      (default: every planned level, in the plan's order)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
levels=("$@")
[ ${#levels[@]} -gt 0 ] || levels=(literal torque75 torque20 dt0.006 dt0.008 dt0.01 kneelock0.1 kneelock0.3
                                   gain1.5 gain6 mutations3.5 mutations14 combination)
runs="$top/runs/screen" docs="$top/data/studies/screen"
# Every run of the screen with one master: the first call pins build/'s (and names its commit).
bin="$runs/bin"
if [ ! -x "$bin/bipedevo-master" ]; then
  mkdir -p "$bin"
  cp "$top/build/master/bipedevo-master" "$bin/"
  git -C "$top" rev-parse HEAD > "$bin/COMMIT"
fi
for level in "${levels[@]}"; do
  for controller in decoupled global; do
    study="screen-$level-$controller"
    [ -f "$top/studies/files/$study.toml" ] || { echo "screen.sh: no study file studies/files/$study.toml" >&2; exit 2; }
    nice -n 19 "$top/build/venv/bin/bipedevo" study run "$study" --seeds 201-206 --runs "$runs" --docs "$docs" --threads 1 --master "$bin/bipedevo-master"
    for seed in 201 202 203 204 205 206; do
      run="$runs/$study-seed$seed" keep="$docs/$study-seed$seed"
      if [ -f "$run/checkpoint.json" ] && [ ! -f "$keep/population.json" ]; then
        "$top/build/venv/bin/bipedevo" screen population "$run/checkpoint.json" > "$keep/population.json.tmp"
        mv "$keep/population.json.tmp" "$keep/population.json"
      fi
    done
  done
done
