#!/usr/bin/env bash
# Bad command-line input: a clear message naming the problem and a non-zero exit, before any work.
source "$(dirname "$0")/lib.sh"

# expect_failure NAME PATTERN CMD...: CMD exits non-zero and its stderr matches PATTERN
expect_failure() {
  local name=$1 pattern=$2; shift 2
  set +e; timeout 30 "$@" >"$TMP/out" 2>"$TMP/err"; local code=$?; set -e
  [ "$code" -ne 0 ] || fail "$name: exited 0"
  [ "$code" -ne 124 ] || fail "$name: hung"
  grep -qE -- "$pattern" "$TMP/err" || { cat "$TMP/err"; fail "$name: stderr does not match /$pattern/"; }
  pass "$name (exit $code)"
}

expect_failure "unknown flag" "--no-such-flag" "$MASTER" --no-such-flag
# bipedevo-robustness's gait-cycle curve: a push row that is not a step of the walk is named.
ROBUSTNESS="$(dirname "$MASTER")/../tools/bipedevo-robustness"
GENOME="$(dirname "$0")/../../data/reproduction/decoupled-seed1/best.json"
expect_failure "bad curve row" "--curve-rows: 'abc' is not a step in \[0, 5000\)" "$ROBUSTNESS" --eval "$GENOME" --curve-rows 10,abc
expect_failure "curve row past the walk" "--curve-rows: '5000' is not a step" "$ROBUSTNESS" --eval "$GENOME" --curve-rows 5000
expect_failure "bad controller" "controller must be" "$MASTER" --controller cpg --out "$TMP/a"
expect_failure "population split" "must equal the population" "$MASTER" --population 150 --survivors 100 --out "$TMP/a"
expect_failure "out-of-range model value" "time_step_s must be in" "$MASTER" --time-step-s 5 --out "$TMP/a"
expect_failure "not a number" "--seed" "$MASTER" --seed abc --out "$TMP/a"
mkdir -p "$TMP/ro" && chmod 555 "$TMP/ro"
if [ "$(id -u)" -ne 0 ]; then
  expect_failure "unwritable output folder" "not writable|cannot create" "$MASTER" --out "$TMP/ro/x"
fi
touch "$TMP/file"
expect_failure "output folder is a file" "cannot create output folder" "$MASTER" --out "$TMP/file/x"
expect_failure "missing config file" "none.toml was not readable" "$MASTER" --config "$TMP/none.toml" --out "$TMP/a"
expect_failure "resume without a run" "cannot resume" "$MASTER" --resume "$TMP/nothing"

# An endpoint already in use: a second master on the same endpoint.
"$MASTER" --out "$TMP/first" --bind "ipc://$TMP/busy.ipc" --status-bind "tcp://127.0.0.1:*" >"$TMP/first.log" 2>&1 &
PIDS+=($!)
wait_for grep -q "progress requests answered on" "$TMP/first.log" || fail "first master did not start"
expect_failure "endpoint in use" "cannot bind status endpoint tcp://127.0.0.1:" \
  "$MASTER" --out "$TMP/second" --bind "ipc://$TMP/other.ipc" --status-bind "$(grep -o 'progress requests answered on [^ ]*' "$TMP/first.log" | awk '{print $5}' || true)"
expect_failure "two masters on one output folder" "in use by another master" "$MASTER" --out "$TMP/first" --bind "ipc://$TMP/x.ipc"

# The worker's side.
expect_failure "worker without a mode" "--connect ENDPOINT" "$WORKER"
expect_failure "missing genome file" "cannot open file" "$WORKER" --eval "$TMP/none.json"
echo '{"controller": "decoupled", "genes": [0.1, 0.2' > "$TMP/trunc.json"
expect_failure "malformed genome JSON" "not valid JSON" "$WORKER" --eval "$TMP/trunc.json"
python3 -c 'import json; print(json.dumps({"controller": "global", "genes": [0.0] * 60}))' > "$TMP/short.json"
expect_failure "wrong genome length" "must have 72 genes, got 60" "$WORKER" --eval "$TMP/short.json"
python3 -c 'import json; g=[0.0]*60; g[5]=3.0; print(json.dumps({"controller": "decoupled", "genes": g}))' > "$TMP/range.json"
expect_failure "gene out of range" "gene 5 must be in \[-1, 1\], got 3" "$WORKER" --eval "$TMP/range.json"
expect_failure "bad thread count" "--threads must be in" "$WORKER" --connect "ipc://$TMP/w.ipc" --threads 0
expect_failure "status with nobody there" "no answer from" "$STATUS" --connect "ipc://$TMP/nobody.ipc" --timeout-ms 200

# A good genome evaluates, prints the documented JSON and writes the trace.
python3 -c 'import json; print(json.dumps({"controller": "decoupled", "genes": [0.0] * 60}))' > "$TMP/zero.json"
"$WORKER" --eval "$TMP/zero.json" --steps 300 --trace "$TMP/trace.csv" > "$TMP/eval.json" || fail "--eval of a good genome"
python3 - "$TMP/eval.json" "$TMP/trace.csv" <<'PY' || fail "--eval output"
import csv, json, sys
result = json.load(open(sys.argv[1]))
assert set(["fitness", "steps", "stop", "controller"]) <= set(result), result
rows = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == result["steps"], (len(rows), result["steps"])
for column in ["step", "time", "waist_sagittal", "left_hip_roll", "right_knee_vel", "left_contact", "left_foot_x",
               "right_hip_pitch_motor"]:
    assert column in rows[0], column
PY
pass "--eval prints fitness, steps, stop, controller and writes one trace row per step"
# Evaluating under other settings than the genome's own says so.
"$MASTER" --local-threads 1 --population 6 --survivors 3 --crossover-pairs 1 --mutated-copies 1 --generations 1 \
  --steps 100 --out "$TMP/tiny" >/dev/null 2>&1 || fail "tiny run"
"$WORKER" --eval "$TMP/tiny/best.json" --steps 100 --friction-mu 0.5 >"$TMP/other.json" 2>"$TMP/other.err"
grep -q "settings_match\":false" "$TMP/other.json" || fail "settings mismatch not reported"
grep -q "may not carry over" "$TMP/other.err" || fail "settings mismatch not warned"
pass "a genome evaluated under other settings says so"
# A model flag changes only its own setting: the genome's other recorded settings stay.
"$MASTER" --local-threads 1 --population 6 --survivors 3 --crossover-pairs 1 --mutated-copies 1 --generations 1 \
  --steps 100 --time-step-s 0.005 --out "$TMP/tiny5" >/dev/null 2>&1 || fail "tiny run at 0.005 s"
"$WORKER" --eval "$TMP/tiny5/best.json" --steps 100 --friction-mu 1.0 >"$TMP/same.json" 2>"$TMP/same.err"
grep -q "settings_match\":true" "$TMP/same.json" || fail "a flag at the recorded value lost the other recorded settings"
"$WORKER" --eval "$TMP/tiny5/best.json" --steps 100 >"$TMP/recorded.json" 2>/dev/null
[ "$(cut -d, -f1 "$TMP/same.json")" = "$(cut -d, -f1 "$TMP/recorded.json")" ] || fail "the same settings gave another fitness"
pass "--eval: a model flag changes only its own setting"
# --eval without --steps evaluates the horizon the file records it was selected under.
"$WORKER" --eval "$TMP/tiny/best.json" >"$TMP/default-steps.json" 2>/dev/null || fail "--eval without --steps"
/usr/bin/python3 - "$TMP/tiny/best.json" "$TMP/default-steps.json" "$TMP/recorded100.json" <<'PY' || fail "--eval did not default to the recorded evaluation_steps"
import json, sys
genome, result = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert genome["evaluation_steps"] == 100 and result["steps"] <= 100, (genome["evaluation_steps"], result)
assert result["fitness"] == genome["fitness"], (result["fitness"], genome["fitness"])
PY
pass "--eval defaults to the file's evaluation_steps (and so to its recorded fitness)"
# --population alone: the GA's proportions follow it.
"$MASTER" --local-threads 1 --population 20 --generations 2 --steps 50 --out "$TMP/p20" >/dev/null 2>&1 || fail "--population 20 alone"
/usr/bin/python3 - "$TMP/p20/config.json" <<'PY' || fail "--population 20: proportions"
import json, sys
ga = json.load(open(sys.argv[1]))["ga"]
assert (ga["survivors"], ga["crossover_pairs"], ga["mutated_copies"]) == (10, 2, 6), ga
PY
pass "--population alone sets survivors, crossover pairs and mutated copies in the paper's proportions"
# bipedevo-worker serves through bipedevo-worker-serve beside it; without it, it says so.
mkdir -p "$TMP/alone" && cp "$WORKER" "$TMP/alone/"
expect_failure "a worker without bipedevo-worker-serve" "bipedevo-worker-serve is missing" "$TMP/alone/bipedevo-worker" \
  --connect "ipc://$TMP/w.ipc"
"$TMP/alone/bipedevo-worker" --eval "$TMP/tiny/best.json" >/dev/null 2>&1 || fail "--eval needs bipedevo-worker-serve"
pass "--eval runs without bipedevo-worker-serve"
expect_failure "a malformed worker endpoint" 'cannot connect to "garbage"' "$WORKER" --connect garbage
expect_failure "a fresh run over an existing one" "already holds a run" "$MASTER" --out "$TMP/tiny" --local-threads 1

# A config file sets flags; flags on the command line override it.
printf 'seed = 3\ncontroller = "global"\ntime-step-s = 0.01\n' > "$TMP/run.toml"
"$MASTER" --config "$TMP/run.toml" --seed 4 --local-threads 1 --population 6 --survivors 3 --crossover-pairs 1 \
  --mutated-copies 1 --generations 1 --steps 50 --out "$TMP/cfg" >/dev/null 2>&1 || fail "run with --config"
/usr/bin/python3 - "$TMP/cfg/config.json" <<'PY' || fail "config file or override not applied"
import json, sys
c = json.load(open(sys.argv[1]))
assert c["ga"]["seed"] == 4, c["ga"]["seed"]
assert c["controller"] == "global"
assert c["model"]["time_step_s"] == 0.01
PY
pass "a --config file sets flags and the command line overrides it"
echo "cli e2e: all passed"
