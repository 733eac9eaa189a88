#!/usr/bin/env bash
# The evolution service end to end: real bipedevo-master and bipedevo-worker processes.
source "$(dirname "$0")/lib.sh"

MASTER_FLAGS=(--seed 7 --status-bind "" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000)
master() {  # master OUT ENDPOINT [flags...]: in the foreground, bounded by timeout
  local out=$1 endpoint=$2; shift 2
  timeout 120 "$MASTER" "${SHORT_GA[@]}" "${MASTER_FLAGS[@]}" --out "$out" --bind "$endpoint" "$@"
}
# master_bg OUT ENDPOINT LOG [flags...]: in the background, $! is the master itself (signals reach it)
master_bg() {
  local out=$1 endpoint=$2 log=$3; shift 3
  "$MASTER" "${SHORT_GA[@]}" "${MASTER_FLAGS[@]}" --out "$out" --bind "$endpoint" "$@" >"$log" 2>&1 &
  PIDS+=($!)
  BG_PID=$!
}

# 1. One worker and three workers: byte-identical results.
start_worker w1 "ipc://$TMP/one.ipc"
master "$TMP/one" "ipc://$TMP/one.ipc" --generations 5 >"$TMP/one.log" 2>&1 || fail "run with 1 worker"
for i in 1 2 3; do start_worker "w3$i" "ipc://$TMP/three.ipc"; done
master "$TMP/three" "ipc://$TMP/three.ipc" --generations 5 >"$TMP/three.log" 2>&1 || fail "run with 3 workers"
same_results "$TMP/one" "$TMP/three"
no_errors "$TMP/one.log"; no_errors "$TMP/three.log"
[ "$(wc -l < "$TMP/one/stats.csv")" -eq 6 ] || fail "expected a header and 5 rows in stats.csv"
pass "1 worker and 3 workers give byte-identical stats.csv, best.json, generations/"

# 2. In-process evaluation gives the same results as workers.
master "$TMP/local" "ipc://$TMP/local.ipc" --generations 5 --local-threads 2 >"$TMP/local.log" 2>&1 || fail "local run"
same_results "$TMP/one" "$TMP/local"
pass "in-process threads give the same results as workers"

# 2b. Noise drawn afresh each generation: workers (which get each generation's settings) and
#     in-process threads agree byte for byte, and every genome of a generation is evaluated.
RESAMPLED=(--generations 4 --steps 1000 --evaluation-push-force 40 --evaluation-noise-resample true)
master "$TMP/rs-workers" "ipc://$TMP/three.ipc" "${RESAMPLED[@]}" >"$TMP/rs-workers.log" 2>&1 || fail "resampled run on workers"
master "$TMP/rs-local" "ipc://$TMP/rs-local.ipc" "${RESAMPLED[@]}" --local-threads 2 >"$TMP/rs-local.log" 2>&1 ||
  fail "resampled run in-process"
same_results "$TMP/rs-workers" "$TMP/rs-local"
awk -F, 'NR > 1 && $6 + $7 != 20 { bad = 1 } END { exit bad }' "$TMP/rs-workers/stats.csv" ||
  fail "under resampled noise every generation should evaluate all 20 genomes: $(cat "$TMP/rs-workers/stats.csv")"
fitness() { python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["fitness"]))'; }
recorded=$(fitness < "$TMP/rs-workers/best.json")
again=$("$WORKER" --eval "$TMP/rs-workers/best.json" | fitness)
[ "$recorded" = "$again" ] || fail "the resampled best re-evaluates to $again, its file says $recorded"
pass "resampled noise: workers and threads byte-identical, survivors re-evaluated each generation"

# 2c. The cut-off: each generation's threshold and speed reach the workers in its settings, so
#     workers and in-process threads agree byte for byte, walks are cut ("hopeless" column), and
#     the best's file (which leaves the cut-off out) reproduces its fitness.
CUT=(--generations 6 --steps 1000 --evaluation-cutoff-factor 1.25)
master "$TMP/cut-workers" "ipc://$TMP/three.ipc" "${CUT[@]}" >"$TMP/cut-workers.log" 2>&1 || fail "cut-off run on workers"
master "$TMP/cut-local" "ipc://$TMP/cut-local.ipc" "${CUT[@]}" --local-threads 2 >"$TMP/cut-local.log" 2>&1 ||
  fail "cut-off run in-process"
same_results "$TMP/cut-workers" "$TMP/cut-local"
cut=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "hopeless") c = i } NR > 1 { n += $c } END { print n + 0 }' \
  "$TMP/cut-workers/stats.csv")
[ "$cut" -gt 0 ] || fail "the cut-off should cut some walk: $(cat "$TMP/cut-workers/stats.csv")"
recorded=$(fitness < "$TMP/cut-workers/best.json")
again=$("$WORKER" --eval "$TMP/cut-workers/best.json" | fitness)
[ "$recorded" = "$again" ] || fail "the cut-off run's best re-evaluates to $again, its file says $recorded"
pass "cut-off: workers and threads byte-identical, walks cut: $cut, the best reproduces"

# 3. Progress over the status socket, from a master waiting for its first worker (tcp, port
#    chosen by the system and read back from the log).
master_bg "$TMP/status" "tcp://127.0.0.1:*" "$TMP/status.log" --generations 5 --status-bind "tcp://127.0.0.1:*"
status_master=$BG_PID
wait_for grep -q "progress requests answered on" "$TMP/status.log" || fail "master did not bind"
work_endpoint=$(grep -o "waiting for workers on tcp://[0-9.:]*" "$TMP/status.log" | awk '{print $5}')
status_endpoint=$(grep -o "progress requests answered on tcp://[0-9.:]*" "$TMP/status.log" | awk '{print $5}')
json=$("$STATUS" --connect "$status_endpoint" --json) || fail "status query"
echo "$json" | grep -q '"generation":0' || fail "status: generation 0 expected: $json"
echo "$json" | grep -q '"workers_connected":0' || fail "status: no workers expected: $json"
echo "$json" | grep -q '"state":"waiting_for_workers"' || fail "status: waiting expected: $json"
start_worker ws "$work_endpoint"
wait ${status_master} || fail "status run"
same_results "$TMP/one" "$TMP/status"
"$STATUS" --connect "$status_endpoint" --timeout-ms 300 >/dev/null 2>&1 && fail "status answered after the master exited"
pass "status --json reports generation, workers and state; the run still matches"

# Longer runs for the fault tests, so that a kill lands mid-run: population 40, full evaluations.
LONGER_GA=(--population 40 --survivors 20 --crossover-pairs 5 --mutated-copies 10 --steps 2000)

# 4. Workers started before the master; a run stopped after generation 2 (Ctrl-C) and resumed
#    equals the uninterrupted run; so does one killed with SIGKILL and restarted under the same
#    running workers.
start_worker wr1 "ipc://$TMP/resume.ipc"; start_worker wr2 "ipc://$TMP/resume.ipc"
sleep 0.5
master "$TMP/full" "ipc://$TMP/resume.ipc" --generations 20 "${LONGER_GA[@]}" >"$TMP/full.log" 2>&1 || fail "full run"
master "$TMP/part" "ipc://$TMP/resume.ipc" --generations 3 "${LONGER_GA[@]}" >"$TMP/part.log" 2>&1 || fail "part run"
master "$TMP/part" "ipc://$TMP/resume.ipc" --resume "$TMP/part" --generations 20 "${LONGER_GA[@]}" >"$TMP/part2.log" 2>&1 \
  || fail "resume"
same_results "$TMP/full" "$TMP/part"
pass "stopped after generation 2 and resumed: identical to the uninterrupted run"

master_bg "$TMP/killed" "ipc://$TMP/resume.ipc" "$TMP/killed.log" --generations 20 "${LONGER_GA[@]}"
killed=$BG_PID
wait_for rows_at_least "$TMP/killed/stats.csv" 4 || fail "no progress before the kill"
kill -9 "$killed"; wait "$killed" 2>/dev/null || true
rows_at_least "$TMP/killed/stats.csv" 21 && fail "the run ended before the kill: make it longer"
master "$TMP/killed" "ipc://$TMP/resume.ipc" --resume "$TMP/killed" --generations 20 "${LONGER_GA[@]}" \
  >"$TMP/killed2.log" 2>&1 || fail "resume after SIGKILL"
same_results "$TMP/full" "$TMP/killed"
grep -q "resuming" "$TMP/killed2.log" || fail "the restarted master did not resume"
pass "master killed (SIGKILL) mid-run, restarted under running workers: identical results"

master_bg "$TMP/int" "ipc://$TMP/resume.ipc" "$TMP/int.log" --generations 20 "${LONGER_GA[@]}"
interrupted=$BG_PID
wait_for rows_at_least "$TMP/int/stats.csv" 3 || fail "no progress before SIGINT"
kill -INT "$interrupted"
set +e; wait "$interrupted"; code=$?; set -e
[ "$code" -eq 130 ] || fail "SIGINT should exit 130, got $code"
grep -q "Resume with" "$TMP/int.log" || fail "no resume hint after SIGINT"
timeout 120 "$MASTER" --resume "$TMP/int" >"$TMP/int2.log" 2>&1 || fail "resume after SIGINT (--resume DIR alone)"
same_results "$TMP/full" "$TMP/int"
pass "Ctrl-C leaves a resumable checkpoint (exit 130); --resume DIR alone finishes identically"

# In-process evaluation stops on SIGTERM too, and resumes identically.
master_bg "$TMP/lterm" "ipc://$TMP/lterm.ipc" "$TMP/lterm.log" --generations 20 "${LONGER_GA[@]}" --local-threads 2
wait_for rows_at_least "$TMP/lterm/stats.csv" 3 || fail "no progress before SIGTERM"
kill -TERM "$BG_PID"
set +e; wait "$BG_PID"; code=$?; set -e
[ "$code" -eq 130 ] || fail "SIGTERM with --local-threads should exit 130, got $code"
timeout 120 "$MASTER" --resume "$TMP/lterm" >"$TMP/lterm2.log" 2>&1 || fail "resume after SIGTERM (local threads)"
same_results "$TMP/full" "$TMP/lterm"
pass "SIGTERM stops an in-process run too; it resumes identically"

# 5. A worker killed (SIGKILL) mid-run: its work is re-sent; results unchanged.
start_worker wk1 "ipc://$TMP/kill.ipc"; victim=$LAST_PID; start_worker wk2 "ipc://$TMP/kill.ipc"
master_bg "$TMP/wkill" "ipc://$TMP/kill.ipc" "$TMP/wkill.log" --generations 20 "${LONGER_GA[@]}" --min-workers 2
run=$BG_PID
wait_for rows_at_least "$TMP/wkill/stats.csv" 3 || fail "no progress"
kill -9 "$victim"
wait "$run" || fail "run with a killed worker"
same_results "$TMP/full" "$TMP/wkill"
grep -qE "lost \((heartbeat timeout|unreachable)\)" "$TMP/wkill.log" || fail "the master never noticed the killed worker"
pass "a worker killed mid-run loses no genome: identical results"
# 6. A worker that hangs (SIGSTOP) is dropped after the heartbeat timeout and its work re-sent;
#    resumed (SIGCONT), its late, duplicate results are ignored (or it drops them); results unchanged.
start_worker wh1 "ipc://$TMP/hang.ipc"; hung=$LAST_PID; start_worker wh2 "ipc://$TMP/hang.ipc"
master_bg "$TMP/hang" "ipc://$TMP/hang.ipc" "$TMP/hang.log" --generations 20 "${LONGER_GA[@]}" --min-workers 2 --log-level debug
run=$BG_PID
wait_for rows_at_least "$TMP/hang/stats.csv" 3 || fail "no progress"
kill -STOP "$hung"
wait_for grep -q "lost (heartbeat timeout)" "$TMP/hang.log" || fail "the hung worker was never dropped"
kill -CONT "$hung"
wait "$run" || fail "run with a hung worker"
same_results "$TMP/full" "$TMP/hang"
# What it held when it froze either comes back late — from its old connection (which the master
# no longer knows) or after it reconnected (as an unrequested result), ignored and counted — or
# the worker, finding the master silent, drops it itself and says so. Which one is a race.
held=$(grep -o "lost (heartbeat timeout): [0-9]* evaluations re-queued" "$TMP/hang.log" | head -1 | awk '{print $4}')
if [ "${held:-0}" -gt 0 ]; then
  if grep -qE "ignored a late or unrequested result|result(_batch)? from a peer that has not said hello" "$TMP/hang.log"; then
    grep -qE "late results: [1-9]|unknown workers: [1-9]" "$TMP/hang.log" || fail "late results not counted"
  else
    grep -qE "discarded [0-9]+ result\(s\) finished while disconnected|dropped [0-9]+ queued evaluation" "$TMP/wh1.log" \
      || fail "the hung worker's $held held evaluations were neither seen late by the master nor dropped by the worker"
  fi
fi
pass "a hung worker (SIGSTOP) is dropped, its held work ignored when late or dropped by it: identical results"

# 7. All workers gone for a while, then new ones join: the master waits, says so, carries on.
start_worker wg1 "ipc://$TMP/gone.ipc"; g1=$LAST_PID; start_worker wg2 "ipc://$TMP/gone.ipc"; g2=$LAST_PID
master_bg "$TMP/gone" "ipc://$TMP/gone.ipc" "$TMP/gone.log" --generations 20 "${LONGER_GA[@]}" --min-workers 2 --status-bind "ipc://$TMP/gone-status.ipc"
run=$BG_PID
wait_for rows_at_least "$TMP/gone/stats.csv" 3 || fail "no progress"
kill -9 "$g1" "$g2"
wait_for grep -q "waiting for workers: [0-9]* evaluations pending" "$TMP/gone.log" || fail "the master did not say it is waiting"
wait_for sh -c "'$STATUS' --connect 'ipc://$TMP/gone-status.ipc' --json | grep -q waiting_for_workers" \
  || fail "progress did not show waiting_for_workers"
start_worker wg3 "ipc://$TMP/gone.ipc"
wait "$run" || fail "run after all workers were gone"
same_results "$TMP/full" "$TMP/gone"
pass "all workers gone, the master waits (log and progress), a new worker finishes the run: identical results"

for log in "$TMP"/*.log; do no_errors "$log"; done
echo "service e2e: all passed"
