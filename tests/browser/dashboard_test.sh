# The live dashboard of a real run (master with --local-threads: its status socket must answer
# while it evaluates), in a real browser; the master killed and resumed under it; the HTTP port's
# answers to bad and hostile requests. bash dashboard_test.sh MASTER WORKER STATUS ROGUE
source "$(dirname "$0")/../e2e/lib.sh"
here=$(cd "$(dirname "$0")" && pwd)
DASHBOARD=$(dirname "$MASTER")/../dashboard/bipedevo-dashboard
GA=(--seed 3 --generations 400 --local-threads 1 --log-level info)

"$MASTER" "${GA[@]}" --out "$TMP/run" --status-bind "tcp://127.0.0.1:*" >"$TMP/master.log" 2>&1 &
PIDS+=($!); master=$!
wait_for grep -q "progress requests answered on" "$TMP/master.log" || fail "master did not start"
status=$(grep -o "progress requests answered on tcp://[0-9.:]*" "$TMP/master.log" | awk '{print $5}')
"$DASHBOARD" --connect "$status" --http-bind 127.0.0.1:0 --poll-ms 300 --timeout-ms 800 >"$TMP/dashboard.log" 2>&1 &
PIDS+=($!)
wait_for grep -q "dashboard of" "$TMP/dashboard.log" || fail "dashboard did not start: $(cat "$TMP/dashboard.log")"
url=$(grep -o "http://127.0.0.1:[0-9]*/" "$TMP/dashboard.log")
pass "dashboard of $status on $url"

# The browser test asks for the master to go and come back through files in $TMP/control; the
# restarted master is the harness subshell's child, so its pid goes through a file.
mkdir -p "$TMP/control"
trap 'kill -9 "$(cat "$TMP/master2.pid" 2>/dev/null)" 2>/dev/null || true; cleanup' EXIT
(
  while [ ! -e "$TMP/control/kill-master" ]; do sleep 0.1; done
  kill -9 "$master"; touch "$TMP/control/kill-master.done"
  while [ ! -e "$TMP/control/restart-master" ]; do sleep 0.1; done
  "$MASTER" --resume "$TMP/run" --status-bind "$status" >"$TMP/master2.log" 2>&1 &
  echo $! > "$TMP/master2.pid"
  touch "$TMP/control/restart-master.done"
) &
PIDS+=($!)
node "$here/dashboard_test.mjs" "$url" "$TMP/control" "${DASHBOARD_SCREENSHOTS:-}"
PIDS+=("$(cat "$TMP/master2.pid")")

# HTTP: read-only, bounded, clear about what it refuses.
code() { curl -s -o "$TMP/body" -w "%{http_code}" "$@"; }
[ "$(code "${url}nowhere")" = 404 ] && grep -q "no such page" "$TMP/body" || fail "unknown URL: $(cat "$TMP/body")"
[ "$(code -X POST -d x=1 "${url}api/status")" = 405 ] && grep -q "read-only" "$TMP/body" || fail "POST: $(cat "$TMP/body")"
[ "$(code -X DELETE "${url}api/history")" = 405 ] || fail "DELETE was not refused"
[ "$(code "${url}api/history?from=-1")" = 400 ] && grep -q "generation number" "$TMP/body" || fail "bad from"
[ "$(code "${url}api/replay?generation=abc")" = 400 ] || fail "bad generation"
head -c 2000000 /dev/zero | tr '\0' 'a' > "$TMP/big"
big=$(code -X POST --data-binary @"$TMP/big" "${url}api/status" || true)
[ "$big" = 413 ] || [ "$big" = 000 ] || fail "a 2 MB request was answered with $big"
long=$(code -H "X-Junk: $(head -c 100000 /dev/zero | tr '\0' 'b')" "${url}api/status" || true)
[ "$long" != 200 ] || fail "a 100 kB header was accepted"
port=$(echo "$url" | grep -o '[0-9]*/$' | tr -d /)
(exec 3<>"/dev/tcp/127.0.0.1/$port" && printf 'GARBAGE \0\1\2\r\n\r\n' >&3 && timeout 5 cat <&3 >/dev/null) || true
[ "$(code "${url}api/status")" = 200 ] || fail "the dashboard stopped answering after hostile requests"
pass "unknown URL 404, writes 405, bad parameters 400, huge requests refused; it still serves"

# A run folder with a malformed genome: the replay names the problem.
mkdir -p "$TMP/bad/generations"
echo '{"controller": "decoupled", "genes": [0.5]}' > "$TMP/bad/generations/0000.json"
"$DASHBOARD" --connect tcp://127.0.0.1:1 --run "$TMP/bad" --http-bind 127.0.0.1:0 >"$TMP/bad.log" 2>&1 &
PIDS+=($!)
wait_for grep -q "dashboard of" "$TMP/bad.log" || fail "dashboard with --run did not start"
bad_url=$(grep -o "http://127.0.0.1:[0-9]*/" "$TMP/bad.log")
[ "$(code "${bad_url}api/replay?generation=0")" = 422 ] && grep -q "genes" "$TMP/body" || fail "bad genome: $(cat "$TMP/body")"
pass "a wrong-length genome gets 422 naming the genes: $(cat "$TMP/body")"
"$DASHBOARD" --http-bind nonsense >/dev/null 2>"$TMP/err" && fail "accepted --http-bind nonsense"
grep -q "HOST:PORT" "$TMP/err" || fail "bad --http-bind message: $(cat "$TMP/err")"
"$DASHBOARD" --run "$TMP/nothing" >/dev/null 2>"$TMP/err" && fail "accepted a missing --run"
grep -q "not a run folder" "$TMP/err" || fail "bad --run message"
no_errors "$TMP/master.log"

# A run of islands: one curve per island, migrations marked, the best island's generation replayed.
"$MASTER" --seed 4 --generations 400 --local-threads 1 --islands 3 --migration-interval 3 --migrants 2 \
  --out "$TMP/islands" --status-bind "tcp://127.0.0.1:*" >"$TMP/islands.log" 2>&1 &
PIDS+=($!)
wait_for grep -q "progress requests answered on" "$TMP/islands.log" || fail "islands master did not start"
status=$(grep -o "progress requests answered on tcp://[0-9.:]*" "$TMP/islands.log" | awk '{print $5}')
"$DASHBOARD" --connect "$status" --http-bind 127.0.0.1:0 --poll-ms 300 --timeout-ms 800 >"$TMP/islands-dashboard.log" 2>&1 &
PIDS+=($!)
wait_for grep -q "dashboard of" "$TMP/islands-dashboard.log" || fail "islands dashboard did not start"
node "$here/dashboard_islands_test.mjs" "$(grep -o "http://127.0.0.1:[0-9]*/" "$TMP/islands-dashboard.log")" 3 \
  "${DASHBOARD_SCREENSHOTS:-}"
# A MAP-Elites run (the dashboard reads its archive from --run): the heat map and a cell's replay.
"$MASTER" --seed 2 --algorithm map-elites --map-descriptors duty_factor,knee_angle --map-ranges 0:1,-1.6:0 \
  --map-cells 12 --map-initial-batch 60 --map-batch-size 30 --map-batches 100000 --steps 1500 --local-threads 1 \
  --out "$TMP/map" --status-bind "tcp://127.0.0.1:*" >"$TMP/map.log" 2>&1 &
PIDS+=($!)
wait_for grep -q "progress requests answered on" "$TMP/map.log" || fail "MAP-Elites master did not start"
status=$(grep -o "progress requests answered on tcp://[0-9.:]*" "$TMP/map.log" | awk '{print $5}')
"$DASHBOARD" --connect "$status" --run "$TMP/map" --http-bind 127.0.0.1:0 --poll-ms 300 --timeout-ms 800 \
  >"$TMP/map-dashboard.log" 2>&1 &
PIDS+=($!)
wait_for grep -q "dashboard of" "$TMP/map-dashboard.log" || fail "MAP-Elites dashboard did not start"
map_url=$(grep -o "http://127.0.0.1:[0-9]*/" "$TMP/map-dashboard.log")
node "$here/dashboard_map_test.mjs" "$map_url" "${DASHBOARD_SCREENSHOTS:-}"
[ "$(code "${map_url}api/replay?cell=99999")" = 404 ] && grep -q "holds no elite" "$TMP/body" || fail "empty cell: $(cat "$TMP/body")"
[ "$(code "${url}api/archive")" = 404 ] && grep -q '"map_elites":false' "$TMP/body" || fail "archive without --run: $(cat "$TMP/body")"
pass "an empty cell's replay 404 naming it; the archive without --run 404 saying it needs one"
# A run on a body from a file (the committed quadruped): its replay is that body's, from the run
# folder's config.json; without --run the dashboard cannot know the body and says so.
QUAD="$(cd "$here/../.." && pwd)/docs/bodies/quadruped.urdf"
"$MASTER" --seed 3 --body "$QUAD" --population 20 --survivors 10 --crossover-pairs 3 --mutated-copies 4 --steps 300 \
  --generations 2 --local-threads 1 --out "$TMP/quad" --status-bind "" >"$TMP/quad.log" 2>&1 || fail "a quadruped run: $(tail -3 "$TMP/quad.log")"
"$DASHBOARD" --connect tcp://127.0.0.1:1 --run "$TMP/quad" --http-bind 127.0.0.1:0 >"$TMP/quad-dashboard.log" 2>&1 &
PIDS+=($!)
wait_for grep -q "dashboard of" "$TMP/quad-dashboard.log" || fail "quadruped dashboard did not start"
quad_url=$(grep -o "http://127.0.0.1:[0-9]*/" "$TMP/quad-dashboard.log")
[ "$(code "${quad_url}api/replay?generation=1")" = 200 ] || fail "a quadruped generation's replay: $(head -c 300 "$TMP/body")"
python3 - "$TMP/body" "$TMP/quad/generations/0001.json" <<'EOF2' || fail "the quadruped replay's header"
import json, struct, sys
payload = open(sys.argv[1], "rb").read()
(length,) = struct.unpack("<I", payload[:4])
header = json.loads(payload[4:4 + length])
assert header["legs"] == ["front_left", "front_right", "hind_left", "hind_right"], header["legs"]
assert header["bodies"] == 9 and header["stride"] == 1 + 7 * 9 + 7 * 4, (header["bodies"], header["stride"])
assert header["about"]["fitness"] == json.load(open(sys.argv[2]))["fitness"], header["about"]
EOF2
mkdir -p "$TMP/quad-genomes/generations"
cp "$TMP/quad/generations/0001.json" "$TMP/quad-genomes/generations/"
echo '{}' > "$TMP/quad-genomes/config.json"
"$DASHBOARD" --connect tcp://127.0.0.1:1 --run "$TMP/quad-genomes" --http-bind 127.0.0.1:0 >"$TMP/quad-nobody.log" 2>&1 &
PIDS+=($!)
wait_for grep -q "dashboard of" "$TMP/quad-nobody.log" || fail "dashboard without the body did not start"
nobody_url=$(grep -o "http://127.0.0.1:[0-9]*/" "$TMP/quad-nobody.log")
[ "$(code "${nobody_url}api/replay?generation=1")" = 422 ] && grep -q "records no body" "$TMP/body" \
  || fail "a quadruped genome without its body: $(cat "$TMP/body")"
pass "a quadruped run's replay: its 9 bodies and 4 legs, its recorded fitness; without its body, 422 naming it"
echo "dashboard: all passed"
