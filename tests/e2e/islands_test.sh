#!/usr/bin/env bash
# Runs of islands end to end: real master and worker processes. The same files whatever the
# workers, after the master is killed and resumed and a worker lost, without migration each
# island the single run of its seed; an island's best re-evaluates to its fitness.
source "$(dirname "$0")/lib.sh"

FLAGS=(--seed 5 --status-bind "" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 "${SHORT_GA[@]}")
ISLANDS=(--islands 3 --migration-interval 2 --migrants 2 --topology random)

# 1. One worker and three workers: the same files.
start_worker w1 "ipc://$TMP/one.ipc"
master "$TMP/one" "ipc://$TMP/one.ipc" "${ISLANDS[@]}" --generations 7 || fail "islands on 1 worker: $(tail -3 "$TMP/one.log")"
for i in 1 2 3; do start_worker "w3$i" "ipc://$TMP/three.ipc"; done
master "$TMP/three" "ipc://$TMP/three.ipc" "${ISLANDS[@]}" --generations 7 || fail "islands on 3 workers"
same_islands "$TMP/one" "$TMP/three"
no_errors "$TMP/one.log"; no_errors "$TMP/three.log"
[ "$(ls "$TMP/one/migrations" | cut -c1-4 | uniq -c | awk '{print $1 "x" $2}' | tr '\n' ' ')" = "3x0002 3x0004 3x0006 " ] ||
  fail "expected each island's emigrants into generations 2, 4, 6: $(ls "$TMP/one/migrations")"
[ "$(wc -l < "$TMP/one/stats.csv")" -eq 8 ] || fail "expected a header and 7 rows in the run's stats.csv"
grep -q '"island":' "$TMP/one/best.json" || fail "best.json should name its island"
pass "3 islands on 1 worker and on 3 workers: byte-identical files, migrations into generations 2, 4 and 6"

# 2. The best re-evaluates to its recorded fitness (a worker needs nothing but the file).
fitness() { python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["fitness"]))'; }
[ "$(fitness < "$TMP/one/best.json")" = "$("$WORKER" --eval "$TMP/one/best.json" | fitness)" ] ||
  fail "the islands' best does not re-evaluate to its fitness"
pass "the best of the islands re-evaluates to its recorded fitness"

# 3. Killed (SIGKILL) mid-run and resumed, a worker lost meanwhile: the same files as a run that
#    never stopped.
LONG=("${ISLANDS[@]}" --generations 24 --steps 2000)
master "$TMP/whole" "ipc://$TMP/three.ipc" "${LONG[@]}" || fail "uninterrupted islands run"
killed_and_resumed "$TMP/killed" stats.csv 6 "ipc://$TMP/three.ipc" "${FLAGS[@]}" "${LONG[@]}"
same_islands "$TMP/whole" "$TMP/killed"
pass "killed mid-run (and a worker lost), resumed: the same files as the run that never stopped"

# 3b. Checkpoints by time (--checkpoint-interval-s): each island checkpoints after a session's
#     first generation and its last, and in between only once an hour has passed, so a kill
#     loses everything after generation 0, which the resume re-computes. Killed at two points:
#     the same files as the run that never stopped under the default policy, checkpoints included.
same_checkpoints() {
  python3 - "$1" "$2" <<'PY' || fail "checkpoints differ: $1 vs $2"
import glob, json, sys
def body(path):
    state = json.loads(json.load(open(path))["body"])
    state.pop("timing")
    return state
for path in sorted(glob.glob(f"{sys.argv[1]}/islands/*/checkpoint.json")):
    assert body(path) == body(path.replace(sys.argv[1], sys.argv[2], 1)), path
PY
}
for rows in 4 12; do
  killed_and_resumed "$TMP/by-time-$rows" islands/002/stats.csv "$rows" "ipc://$TMP/three.ipc" "${FLAGS[@]}" "${LONG[@]}" \
    --checkpoint-interval-s 3600
  grep -q "island 2: resuming .* after generation 0 (" "$TMP/by-time-$rows.resumed.log" ||
    fail "island 2 did not resume from generation 0: $(grep resuming "$TMP/by-time-$rows.resumed.log")"
  same_islands "$TMP/whole" "$TMP/by-time-$rows"
  same_checkpoints "$TMP/whole" "$TMP/by-time-$rows"
done
pass "checkpoints by time, killed after 3 and after 11 generations and resumed from generation 0's: the same files and checkpoints as the run checkpointed every generation"

# 3c. Faults among many workers: ten worker processes, one of them (a tenth) killed mid-run and
#     another started in its place. Its evaluations are re-queued: the same files as the run that
#     never lost one (the bench's run of it at 1,000 sockets: bench/barrier.sh, "fault").
for i in $(seq 1 10); do start_worker "w10$i" "ipc://$TMP/ten.ipc"; done
victim=$LAST_PID
timeout 120 "$MASTER" "${FLAGS[@]}" "${LONG[@]}" --out "$TMP/faulted" --bind "ipc://$TMP/ten.ipc" >"$TMP/faulted.log" 2>&1 &
PIDS+=($!)
run=$!
wait_for rows_at_least "$TMP/faulted/islands/000/stats.csv" 6 || fail "the faulted run never wrote 6 generations"
[ ! -f "$TMP/faulted/best.json" ] || fail "the faulted run finished before the kill: make it longer"
kill -9 "$victim"
start_worker w10-after "ipc://$TMP/ten.ipc"
wait "$run" || fail "the run that lost a worker: $(tail -3 "$TMP/faulted.log")"
[ "$(grep -cE "worker .* lost \(.*\): [0-9]+ evaluations re-queued" "$TMP/faulted.log")" = 1 ] ||
  fail "expected the loss of one worker logged: $(grep lost "$TMP/faulted.log")"
[ "$(grep -c ' joined (' "$TMP/faulted.log")" = 11 ] ||
  fail "expected ten workers and the replacement to join: $(grep -c ' joined (' "$TMP/faulted.log")"
same_islands "$TMP/whole" "$TMP/faulted"
pass "a tenth of ten workers killed mid-run and replaced ($(grep -oE "[0-9]+ evaluations re-queued" "$TMP/faulted.log")): the same files as the run that never lost one"

# 4. An island of a migrating run is not resumed alone.
if "$MASTER" --resume "$TMP/one/islands/001" >"$TMP/alone.log" 2>&1; then fail "an island resumed alone"; fi
grep -q "island 1 of 3 of the run decoupled-seed5" "$TMP/alone.log" || fail "no named refusal: $(cat "$TMP/alone.log")"
pass "an island of a migrating run refuses to resume alone, naming its run"

# 5. Without migration each island is the single run of its seed: a study's seeds in one run.
master "$TMP/apart" "ipc://$TMP/three.ipc" --islands 3 --migration-interval 0 --generations 5 || fail "independent islands"
[ -z "$(ls "$TMP/apart/migrations")" ] || fail "independent islands migrated"
master "$TMP/seed6" "ipc://$TMP/three.ipc" --generations 5 --seed 6 || fail "single run of seed 6"
same_results "$TMP/apart/islands/001" "$TMP/seed6"
pass "--migration-interval 0: island 1 is the single run of seed 6, byte for byte"

# 6. Seeing it: the metrics name each island (a bounded label) and count the migrations.
port=$(free_port)
"$MASTER" "${FLAGS[@]}" --islands 3 --migration-interval 2 --migrants 2 --generations 400 --local-threads 1 \
  --out "$TMP/seen" --metrics-bind "127.0.0.1:$port" >"$TMP/seen.log" 2>&1 &
PIDS+=($!); seen=$!
wait_for rows_at_least "$TMP/seen/stats.csv" 4 || fail "the watched run made no progress"
metrics=$(curl -s "http://127.0.0.1:$port/metrics")
kill "$seen"; wait "$seen" 2>/dev/null || true
for island in 0 1 2; do
  echo "$metrics" | grep -q "^bipedevo_island_best_fitness{island=\"$island\"} " || fail "no metric for island $island"
done
echo "$metrics" | grep -q "^bipedevo_islands 3" || fail "bipedevo_islands should be 3"
echo "$metrics" | grep -qE "^bipedevo_migrations_total [1-9]" || fail "no migration counted: $(echo "$metrics" | grep migr)"
[ -f "$TMP/seen/generations/0000.json" ] && grep -q '"island":' "$TMP/seen/generations/0000.json" ||
  fail "the run of islands should keep each generation's best (the best island's) for the replay"
pass "metrics: each island's best under a bounded island label, the islands and the migrations counted; generations/ for the replay"
