#!/usr/bin/env bash
# The evaluation service (bipedevo-master --serve) end to end: a real master, real workers, and
# Python clients (tests/e2e/client_service_test.py says what each step checks).
source "$(dirname "$0")/lib.sh"
top=$(cd "$(dirname "$0")/../.." && pwd)

client_port=$(free_port); status_port=$(free_port); cached_port=$(free_port)
"$MASTER" --serve --fitness-cache false --bind "ipc://$TMP/workers.ipc" --client-bind "tcp://127.0.0.1:$client_port" \
  --status-bind "tcp://127.0.0.1:$status_port" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 \
  >"$TMP/master.log" 2>&1 &
PIDS+=($!); master=$!
"$MASTER" --serve --bind "ipc://$TMP/cached.ipc" --client-bind "tcp://127.0.0.1:$cached_port" --status-bind "" \
  >"$TMP/cached.log" 2>&1 &
PIDS+=($!); cached=$!
start_worker w1 "ipc://$TMP/workers.ipc"
start_worker w2 "ipc://$TMP/workers.ipc"; victim=$LAST_PID
start_worker c1 "ipc://$TMP/cached.ipc"
wait_for grep -q "2 connected" "$TMP/master.log" || fail "workers did not join"
wait_for grep -q "1 connected" "$TMP/cached.log" || fail "the cached master's worker did not join"

"$PYTHON" "$top/tests/e2e/client_service_test.py" "tcp://127.0.0.1:$client_port" \
  "tcp://127.0.0.1:$status_port" "$WORKER" "$STATUS" "$victim" "$TMP" "tcp://127.0.0.1:$cached_port" \
  || { tail -20 "$TMP/master.log"; fail "the Python clients' checks"; }

grep -qE "lost \((heartbeat timeout|unreachable)\): [1-9][0-9]* evaluations re-queued" "$TMP/master.log" \
  || fail "the killed worker held no leases: it was not killed mid-batch"
grep -q "silent for 1000 ms: its [0-9]* batch(es) cancelled" "$TMP/master.log" || fail "no cancellation logged"
kill -0 "$master" || fail "the master died"
kill -TERM "$master" "$cached"
wait "$master" || fail "the master did not stop cleanly on SIGTERM"
grep -q "evaluation service stopping: [0-9]* batches served, [1-9][0-9]* refused" "$TMP/master.log" \
  || fail "no summary line"
no_errors "$TMP/master.log"
pass "master log: the worker lost with leases re-queued, the silent client's batches cancelled, a clean stop"

# docs/SERVICE.md's ten lines are python/ten_lines.py, and they run.
/usr/bin/python3 - "$top/docs/SERVICE.md" "$top/python/ten_lines.py" <<'PY' || fail "docs/SERVICE.md's example differs from python/ten_lines.py"
import sys
readme, example = (open(p).read() for p in sys.argv[1:])
assert example.count("\n") == 10 and "```python\n" + example + "```" in readme
PY
# Against a master that verifies every result on a second worker (--verify-fraction 1).
"$MASTER" --serve --verify-fraction 1 --bind "ipc://$TMP/ten.ipc" --client-bind "ipc://$TMP/ten-clients.ipc" \
  --status-bind "" >"$TMP/ten.log" 2>&1 &
PIDS+=($!); ten=$!
start_worker t1 "ipc://$TMP/ten.ipc"
start_worker t2 "ipc://$TMP/ten.ipc"
(cd "$top" && timeout 120 "$PYTHON" python/ten_lines.py "ipc://$TMP/ten-clients.ipc") >"$TMP/ten.out" \
  || fail "the ten-line example"
grep -qE "^best fitness [0-9.-]+ after 1001 evaluations$" "$TMP/ten.out" || fail "ten-line example: $(cat "$TMP/ten.out")"
kill -TERM "$ten"; wait "$ten" || fail "the verifying master did not stop cleanly"
grep -qE "verified: [1-9][0-9]*, disagreements: 0" "$TMP/ten.log" || fail "no result was verified: $(grep incidents "$TMP/ten.log")"
pass "docs/SERVICE.md's ten-line example is python/ten_lines.py and runs, every result verified by a second worker: $(cat "$TMP/ten.out")"
