#!/usr/bin/env bash
# Installs the dependencies (if missing) and builds bipedevo incrementally into build/, saying on
# stderr what it does as it does it (tools/setup_steps.sh); quiet when everything is up to date.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
source "$top/tools/setup_steps.sh"
export setup_started
# --main: only the programs (the main job): their dependencies, and on a first configure no tests
# or benchmarks, so that neither GoogleTest, Google Benchmark nor the test bench is installed.
main=0 deps=()
case "${1:-}" in
  "") ;;
  --main) main=1 deps=(--main) ;;
  *) echo "build.sh: unknown option $1 (the only one is --main: just the programs)" >&2; exit 2 ;;
esac
bash "$top/tools/install-deps.sh" "${deps[@]}" ||
  { echo "[setup] FAILED: the dependencies (tools/install-deps.sh ${deps[*]})" >&2; exit 1; }
# The viewer's packages (three.js, uPlot, esbuild, playwright-core), exactly as the lock file has
# them; again only when the lock file changed.
if ! cmp -s "$top/package-lock.json" "$top/node_modules/.package-lock.json.installed" 2>/dev/null; then
  step "npm ci (the viewer's packages, package-lock.json)" \
    bash -c 'cd "$1" && npm ci --no-audit --no-fund --loglevel=error && cp package-lock.json node_modules/.package-lock.json.installed' _ "$top"
fi
# The tests' command always builds tests and benchmarks; the main job keeps what a build tree has.
options=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
if [ "$main" = 0 ]; then
  options+=(-DBIPEDEVO_BUILD_TESTS=ON -DBIPEDEVO_BUILD_BENCH=ON)
elif [ ! -f "$top/build/CMakeCache.txt" ]; then
  options+=(-DBIPEDEVO_BUILD_TESTS=OFF -DBIPEDEVO_BUILD_BENCH=OFF)
fi
if [ ! -f "$top/build/CMakeCache.txt" ]; then
  step "configure (cmake, build type RelWithDebInfo)" cmake -S "$top" -B "$top/build" "${options[@]}"
else
  cmake -S "$top" -B "$top/build" "${options[@]}" >/dev/null
fi
# The programs: what the main job builds (the tests' command builds everything).
targets=()
[ "$main" = 1 ] && targets=(--target programs)
# make's own "[ 42%] Building ..." lines are the progress; the lines of targets already built are not.
build() {
  cmake --build "$top/build" -j"$(nproc)" "${targets[@]}" |
    { grep --line-buffered -v -E '^\[ *[0-9]+%\] Built target|^Consolidate compiler generated|^\[ *[0-9]+%\] Generating' || true; } >&2
}
if [ -n "$(cmake --build "$top/build" "${targets[@]}" -- -n 2>/dev/null | grep -E -m1 '(c\+\+|g\+\+|/ld|ar qc|protoc|-o )' || true)" ]; then
  step "build (cmake --build, $(nproc) jobs)" build
else
  build
fi
setup_done
