#!/usr/bin/env bash
# MAP-Elites end to end: real master and worker processes. The same archive whatever the workers
# and after the master is killed and resumed with a worker lost; its elites re-evaluate to their
# fitness; bad input named; the default run unchanged by the flags' existence.
source "$(dirname "$0")/lib.sh"

FLAGS=(--seed 3 --status-bind "" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 --steps 800
       --algorithm map-elites --map-descriptors duty_factor,knee_angle --map-ranges 0:1,-1.6:0 --map-cells 10
       --map-initial-batch 60 --map-batch-size 40)
same_archive() {
  for f in qd.csv archive.json best.json; do cmp "$1/$f" "$2/$f" || fail "$f differ: $1 vs $2"; done
  diff -r "$1/elites" "$2/elites" >/dev/null || fail "elites/ differ: $1 vs $2"
}

# 1. One worker and three workers: the same archive.
start_worker w1 "ipc://$TMP/one.ipc"
master "$TMP/one" "ipc://$TMP/one.ipc" --map-batches 8 || fail "MAP-Elites on 1 worker: $(tail -3 "$TMP/one.log")"
for i in 1 2 3; do start_worker "w3$i" "ipc://$TMP/three.ipc"; done
master "$TMP/three" "ipc://$TMP/three.ipc" --map-batches 8 || fail "MAP-Elites on 3 workers"
same_archive "$TMP/one" "$TMP/three"
no_errors "$TMP/one.log"; no_errors "$TMP/three.log"
[ "$(wc -l < "$TMP/one/qd.csv")" -eq 10 ] || fail "expected a header and 9 rows in qd.csv"
elites=$(ls "$TMP/one/elites" | wc -l)
[ "$elites" -gt 3 ] || fail "only $elites elites"
pass "MAP-Elites on 1 worker and on 3 workers: byte-identical qd.csv, archive.json, best.json and $elites elites"

# 2. Every elite re-evaluates to its recorded fitness (a worker needs nothing but the file).
for file in "$TMP/one/elites/"*.json; do
  recorded=$(python3 -c 'import json, sys; print(repr(json.load(open(sys.argv[1]))["fitness"]))' "$file")
  again=$("$WORKER" --eval "$file" | python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["fitness"]))')
  [ "$recorded" = "$again" ] || fail "$file: recorded $recorded, re-evaluated $again"
done
pass "each of the $elites elites re-evaluates to its recorded fitness"

# 3. Killed (SIGKILL) mid-run and resumed, a worker lost meanwhile: the same files as a run that
#    never stopped.
master "$TMP/whole" "ipc://$TMP/three.ipc" --map-batches 30 --steps 2000 || fail "uninterrupted run"
killed_and_resumed "$TMP/killed" qd.csv 6 "ipc://$TMP/three.ipc" "${FLAGS[@]}" --map-batches 30 --steps 2000
same_archive "$TMP/whole" "$TMP/killed"
pass "killed mid-run (and a worker lost), resumed: the same archive as the run that never stopped"

# 4. Islands of MAP-Elites (no migration): island k is byte for byte the single run of seed + k.
master "$TMP/pool" "ipc://$TMP/three.ipc" --map-batches 4 --islands 2 --migration-interval 0 ||
  fail "islands of MAP-Elites: $(tail -3 "$TMP/pool.log")"
master "$TMP/seed4" "ipc://$TMP/three.ipc" --map-batches 4 --seed 4 || fail "MAP-Elites seed 4"
same_archive "$TMP/seed4" "$TMP/pool/islands/001"
[ "$(wc -l < "$TMP/pool/islands.csv")" -eq 3 ] || fail "islands.csv: $(cat "$TMP/pool/islands.csv")"
pass "2 islands of MAP-Elites: island 1 is the single run of seed 4, byte for byte"

# 4b. Islands of MAP-Elites with migration: every 2 batches the best 3 elites of each island go
#     to the next, into their cells if they beat the cells' elites. The same archives on 1 worker
#     and on 3, and after the master is killed mid-run and resumed.
MIGRATE=(--map-batches 6 --islands 3 --migration-interval 2 --migrants 3)
master "$TMP/mig-one" "ipc://$TMP/one.ipc" "${MIGRATE[@]}" || fail "migrating islands: $(tail -3 "$TMP/mig-one.log")"
master "$TMP/mig-three" "ipc://$TMP/three.ipc" "${MIGRATE[@]}" || fail "migrating islands on 3 workers"
for k in 000 001 002; do same_archive "$TMP/mig-one/islands/$k" "$TMP/mig-three/islands/$k"; done
diff -r "$TMP/mig-one/migrations" "$TMP/mig-three/migrations" >/dev/null || fail "migrations/ differ"
[ "$(ls "$TMP/mig-one/migrations" | wc -l)" -eq 9 ] || fail "expected 3 migrations of 3 islands: $(ls "$TMP/mig-one/migrations")"
python3 -c 'import json, sys; m = json.load(open(sys.argv[1])); assert m["to"] == 1 and len(m["migrants"]) == 3, m' \
  "$TMP/mig-one/migrations/0002-from-000.json" || fail "island 0's emigrants at batch 2"
grep -qE "islands/001: [1-3] of 3 immigrants took their cells" "$TMP/mig-one.log" || fail "no immigrant entered island 1"
cmp -s "$TMP/pool/islands/001/qd.csv" "$TMP/mig-one/islands/001/qd.csv" && fail "migration changed nothing in island 1"
killed_and_resumed "$TMP/mig-killed" islands/002/qd.csv 4 "ipc://$TMP/three.ipc" "${FLAGS[@]}" "${MIGRATE[@]}" \
  --map-batches 16 --steps 2000
master "$TMP/mig-whole" "ipc://$TMP/three.ipc" "${MIGRATE[@]}" --map-batches 16 --steps 2000 ||
  fail "uninterrupted migrating islands"
for k in 000 001 002; do same_archive "$TMP/mig-whole/islands/$k" "$TMP/mig-killed/islands/$k"; done
diff -r "$TMP/mig-whole/migrations" "$TMP/mig-killed/migrations" >/dev/null || fail "migrations/ differ after the kill"
pass "3 islands of MAP-Elites with migration: immigrants took cells of island 1; the same archives on 1 and 3 workers and after a kill and resume"

# 5. Bad input named, nothing started.
refused 'unknown gait descriptor "cadence"' --algorithm map-elites --map-descriptors phase_lag,cadence
refused "has min >= max" --algorithm map-elites --map-descriptors veer --map-ranges 1:0
refused "1 to 3 descriptors, got 4" --algorithm map-elites --map-descriptors phase_lag,veer,knee_angle,duty_factor
refused "more than 1000000" --algorithm map-elites --map-descriptors phase_lag,veer,knee_angle --map-cells 101
refused "algorithm must be one of ga, map-elites" --algorithm annealing
refused "--migrants 0 with --migration-interval 2 moves nothing" --algorithm map-elites --islands 2 --migration-interval 2 --migrants 0
if timeout 60 "$MASTER" --resume "$TMP/one" --map-cells 11 >"$TMP/reshaped.log" 2>&1; then fail "resumed another shape"; fi
grep -q "another configuration or archive shape" "$TMP/reshaped.log" || fail "no named refusal: $(cat "$TMP/reshaped.log")"
pass "bad input named: an unknown descriptor, min >= max, 4 descriptors, 1,030,301 cells, an unknown algorithm, islands migrating nothing, a resume with another shape"
