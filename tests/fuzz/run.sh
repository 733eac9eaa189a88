#!/usr/bin/env bash
# Builds the libFuzzer target (clang, ASan + UBSan) into build/fuzz and runs it for a bounded
# time (FUZZ_SECONDS, default 60) from a seed corpus of valid messages. Fails on any crash.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${FUZZ_SECONDS:-60}
out=$top/build/fuzz
mkdir -p "$out/corpus"
command -v clang++ >/dev/null || { echo "fuzz: clang++ is not installed (tools/install-deps.sh)"; exit 1; }
[ -f "$top/build/proto/bipedevo/v2/bipedevo.pb.cc" ] || { echo "fuzz: build the project first"; exit 1; }
sources=("$top"/common/util/*.cpp "$top"/common/sim/*.cpp "$top"/common/net/*.cpp "$top/master/result_validation.cpp" "$top/worker/request_validation.cpp"
         "$top/build/proto/bipedevo/v2/bipedevo.pb.cc" "$top/tests/fuzz/wire_fuzz.cpp")
if [ ! -x "$out/wire_fuzz" ] || [ -n "$(find "${sources[@]}" -newer "$out/wire_fuzz" 2>/dev/null | head -1)" ]; then
  echo "fuzz: building (clang, -fsanitize=fuzzer,address,undefined)"
  clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -I"$top" -I"$top/build/proto" -I/usr/include/eigen3 -DSPDLOG_FMT_EXTERNAL \
    "${sources[@]}" -o "$out/wire_fuzz" -lode $(pkg-config --libs urdfdom tinyxml) -lprotobuf -lspdlog -lfmt -lzmq -lpthread
fi
# Seeds: one valid message of each kind the sides receive.
"$top/build/tests/bipedevo-fuzz-seeds" "$out/corpus"
echo "fuzz: running for $seconds s"
"$out/wire_fuzz" -max_total_time="$seconds" -max_len=70000 -rss_limit_mb=2048 -print_final_stats=1 \
  "$out/corpus" 2>&1 | tee "$out/last-run.log" | grep -E "^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|ERROR|SUMMARY" || true
grep -q "stat::number_of_executed_units" "$out/last-run.log" || { tail -30 "$out/last-run.log"; exit 1; }
if grep -qE "ERROR: (AddressSanitizer|libFuzzer|UndefinedBehaviorSanitizer)|runtime error" "$out/last-run.log"; then
  tail -40 "$out/last-run.log"; exit 1
fi
echo "fuzz: no crash"
