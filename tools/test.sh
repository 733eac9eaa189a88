#!/usr/bin/env bash
# The test command: dependencies, build, then every test (unit tests first, end-to-end last).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/tools/build.sh"
cd "$top/build"
ctest --output-on-failure -L unit -j"$(nproc)"
ctest --output-on-failure -LE unit
