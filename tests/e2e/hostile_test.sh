#!/usr/bin/env bash
# Hostile input during a real run: a rogue peer attacks the master's worker socket (and its
# status socket), another plays master to a real worker. The master must not crash, must name
# each kind of refusal in its log, keep its memory bounded, and end with the results of an
# undisturbed run; the worker must refuse every bad request and still answer a good one.
source "$(dirname "$0")/lib.sh"
ROGUE=$4
# A population of 80: about 40 evaluations queued at each generation's start, so the lying peer
# (capacity 4) gets the 3 leases it must lie about to be dropped whenever it joins.
GA=(--population 80 --survivors 40 --crossover-pairs 10 --mutated-copies 20 --steps 2000 --seed 13 --generations 60
    --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000)
timeout 120 "$MASTER" "${GA[@]}" --local-threads 2 --out "$TMP/calm" >/dev/null 2>&1 || fail "undisturbed run"

"$MASTER" "${GA[@]}" --out "$TMP/attacked" --bind "ipc://$TMP/w.ipc" --status-bind "ipc://$TMP/s.ipc" \
  >"$TMP/master.log" 2>&1 &
PIDS+=($!); master=$!
start_worker w1 "ipc://$TMP/w.ipc"; start_worker w2 "ipc://$TMP/w.ipc"
wait_for rows_at_least "$TMP/attacked/stats.csv" 2 || fail "no progress"
rss_before=$(awk '/VmRSS/ {print $2}' /proc/$master/status)
timeout 60 "$ROGUE" --master "ipc://$TMP/w.ipc" --flood 20000 >"$TMP/rogue.json" || fail "rogue peer (master)"
# The status socket gets garbage too, and a message that is not a progress request.
"$ROGUE" --master "ipc://$TMP/s.ipc" --flood 2000 >/dev/null 2>&1 || true
kill -0 "$master" || fail "the master died (or finished) during the attack: make the run longer"
rss_after=$(awk '/VmRSS/ {print $2}' /proc/$master/status)
"$STATUS" --connect "ipc://$TMP/s.ipc" --json >/dev/null || fail "status socket unusable after the attack"
wait "$master" || fail "the attacked run failed"
same_results "$TMP/calm" "$TMP/attacked"
for why in "malformed message" "oversized message" "wrong protocol version" "no body" "frames" \
           "has not said hello" "unexpected request" "fitness is not finite" "steps, requested" "unknown stop reason" \
           "too many refused results" "status socket: refused"; do
  grep -q "$why" "$TMP/master.log" || fail "the master did not log a refusal for: $why"
done
growth=$(( (rss_after - rss_before) / 1024 ))
[ "$growth" -lt 64 ] || fail "master memory grew by $growth MiB under the flood"
pass "master: every hostile kind refused and logged, no crash, memory +${growth} MiB, results identical"
cat "$TMP/rogue.json"

# A worker facing a rogue master.
start_worker victim "ipc://$TMP/rogue-master.ipc"
timeout 60 "$ROGUE" --worker-bind "ipc://$TMP/rogue-master.ipc" >"$TMP/rogue-worker.json" \
  || { cat "$TMP/rogue-worker.json"; fail "the worker mishandled hostile requests"; }
kill -0 "$LAST_PID" || fail "the worker died"
for why in "malformed message" "wrong protocol version" "oversized message" "must have 60 genes" "not a finite" \
           "must be in \[-1, 1\]" "controller must be" "steps must be in" "not valid JSON" "unknown model setting" \
           "time_step_s must be in"; do
  grep -q "$why" "$TMP/victim.log" || fail "the worker did not log: $why"
done
pass "worker: every bad request refused with an error result, the good ones answered (gait descriptors where asked): $(cat "$TMP/rogue-worker.json")"
# Result validation: with --verify-fraction 1 every result is checked on a second worker; a
# worker that lies about fitness is caught, excluded, and its results redone; results unchanged.
"$MASTER" "${GA[@]}" --generations 15 --verify-fraction 1 --out "$TMP/verified" --bind "ipc://$TMP/v.ipc" \
  --status-bind "" >"$TMP/verified.log" 2>&1 &
PIDS+=($!); master=$!
"$ROGUE" --lie "ipc://$TMP/v.ipc" --seconds 15 >"$TMP/liar.json" 2>&1 &
PIDS+=($!)
sleep 0.3
start_worker v1 "ipc://$TMP/v.ipc"; start_worker v2 "ipc://$TMP/v.ipc"
wait "$master" || fail "verified run"
timeout 120 "$MASTER" "${GA[@]}" --generations 15 --local-threads 2 --out "$TMP/calm15" >/dev/null 2>&1 || fail "calm run"
same_results "$TMP/calm15" "$TMP/verified"
grep -q "returned fitness 42 for genome .* excluded" "$TMP/verified.log" || fail "the liar was not caught"
grep -q "refused hello from excluded worker\|liars excluded: 1" "$TMP/verified.log" || fail "the liar was not excluded"
pass "a worker lying about fitness is caught by verification, excluded; results identical ($(grep -o 'verified: [0-9]*, disagreements: [0-9]*, liars excluded: [0-9]*' "$TMP/verified.log"))"
echo "hostile e2e: all passed"
