#!/usr/bin/env bash
# Installs the dependencies (if missing) and builds bipedevo incrementally into build/.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/tools/install-deps.sh"
# The viewer's packages (three.js, uPlot, esbuild, playwright-core), exactly as the lock file has
# them; again only when the lock file changed.
if ! cmp -s "$top/package-lock.json" "$top/node_modules/.package-lock.json.installed" 2>/dev/null; then
  (cd "$top" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$top/package-lock.json" "$top/node_modules/.package-lock.json.installed"
fi
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$top/build" -j"$(nproc)"
