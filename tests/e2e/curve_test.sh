#!/usr/bin/env bash
# CURVE on the worker and status sockets: a worker with an admitted key runs and gives the same
# results as an unencrypted run; a worker with an unknown key, or without CURVE, is refused.
source "$(dirname "$0")/lib.sh"
KEYGEN=$(dirname "$MASTER")/../tools/bipedevo-keygen
mkdir -p "$TMP/keys/clients"
"$KEYGEN" --out "$TMP/keys" --name master >/dev/null
"$KEYGEN" --out "$TMP/keys" --name good >/dev/null
"$KEYGEN" --out "$TMP/keys" --name stranger >/dev/null
cp "$TMP/keys/good.pub" "$TMP/keys/clients/"
[ "$(stat -c %a "$TMP/keys/good.key")" = 600 ] || fail "secret key file is not private"

GA=("${SHORT_GA[@]}" --seed 9 --generations 4 --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000)
timeout 60 "$MASTER" "${GA[@]}" --local-threads 1 --out "$TMP/plain" >/dev/null 2>&1 || fail "plain run"

"$MASTER" "${GA[@]}" --out "$TMP/curve" --bind "tcp://127.0.0.1:*" --status-bind "tcp://127.0.0.1:*" \
  --curve-secret-key "$TMP/keys/master.key" --curve-clients "$TMP/keys/clients" >"$TMP/master.log" 2>&1 &
PIDS+=($!); master=$!
wait_for grep -q "progress requests answered on" "$TMP/master.log" || fail "master did not start"
work=$(grep -o "waiting for workers on tcp://[0-9.:]*" "$TMP/master.log" | awk '{print $5}')
status=$(grep -o "progress requests answered on tcp://[0-9.:]*" "$TMP/master.log" | awk '{print $5}')

# Strangers first: with only them connected the run must not move.
start_worker stranger "$work" --curve-server-key "$TMP/keys/master.pub" --curve-secret-key "$TMP/keys/stranger.key"
start_worker plain "$work"
sleep 1.5
grep -q "joined" "$TMP/master.log" && fail "a worker without an admitted key joined"
grep -q "unknown CURVE key" "$TMP/master.log" || fail "the refused key was not logged"
"$STATUS" --connect "$status" --timeout-ms 500 >/dev/null 2>&1 && fail "status answered a client without keys"
"$STATUS" --connect "$status" --timeout-ms 500 --curve-server-key "$TMP/keys/master.pub" \
  --curve-secret-key "$TMP/keys/stranger.key" >/dev/null 2>&1 && fail "status answered a stranger's key"
"$STATUS" --connect "$status" --json --curve-server-key "$TMP/keys/master.pub" \
  --curve-secret-key "$TMP/keys/good.key" | grep -q '"workers_connected":0' || fail "status with the good key"
pass "unknown keys and plain clients are refused (workers and status), the admitted key is answered"

# The dashboard over CURVE: live with the admitted key, unreachable with a stranger's.
DASHBOARD=$(dirname "$MASTER")/../dashboard/bipedevo-dashboard
for key in good stranger; do  # a dashboard with each client key (not in $(...): PIDS must see it)
  "$DASHBOARD" --connect "$status" --http-bind 127.0.0.1:0 --poll-ms 100 --timeout-ms 500 \
    --curve-server-key "$TMP/keys/master.pub" --curve-secret-key "$TMP/keys/$key.key" >"$TMP/dashboard-$key.log" 2>&1 &
  PIDS+=($!)
  wait_for grep -q "dashboard of" "$TMP/dashboard-$key.log" || fail "dashboard ($key) did not start"
done
good_url=$(grep -o "http://127.0.0.1:[0-9]*/" "$TMP/dashboard-good.log")
stranger_url=$(grep -o "http://127.0.0.1:[0-9]*/" "$TMP/dashboard-stranger.log")
wait_for sh -c "curl -s ${good_url}api/status | grep -q '\"reachable\":true'" || fail "the dashboard with the admitted key"
sleep 1
curl -s "${stranger_url}api/status" | grep -q '"reachable":false' || fail "a dashboard with a stranger's key was answered"
pass "the dashboard works over CURVE with an admitted key; a stranger's key gets nothing"

start_worker good "$work" --curve-server-key "$TMP/keys/master.pub" --curve-secret-key "$TMP/keys/good.key"
wait "$master" || fail "CURVE run"
same_results "$TMP/plain" "$TMP/curve"
[ "$(grep -c "joined" "$TMP/master.log")" -eq 1 ] || fail "exactly one worker should have joined"
pass "a worker with an admitted key runs the job: results identical to the unencrypted run"

expect_usage() { "$@" >/dev/null 2>"$TMP/err" && fail "accepted: $*"; grep -q "$PATTERN" "$TMP/err" || { cat "$TMP/err"; fail "message"; }; }
PATTERN="needs both" expect_usage "$MASTER" --curve-secret-key "$TMP/keys/master.key" --out "$TMP/x"
PATTERN="not a CURVE key" expect_usage "$WORKER" --connect "$work" --curve-server-key "$TMP/keys/clients" \
  --curve-secret-key "$TMP/keys/good.key"
pass "incomplete or malformed key options are refused with a message"
echo "curve e2e: all passed"
