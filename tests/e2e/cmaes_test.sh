#!/usr/bin/env bash
# CMA-ES end to end (--algorithm cmaes): real master and worker processes. The same run whatever
# the workers and after the master is killed and resumed with a worker lost; the IPOP restart
# doubles the samples; every genome file re-evaluates to its fitness; islands of it; bad input
# named.
source "$(dirname "$0")/lib.sh"

FLAGS=(--seed 4 --status-bind "" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 --steps 600
       --algorithm cmaes --cmaes-lambda 12)
same_run() {
  for f in stats.csv cmaes.csv best.json checkpoint.json; do cmp "$1/$f" "$2/$f" || fail "$f differ: $1 vs $2"; done
  diff -r "$1/generations" "$2/generations" >/dev/null || fail "generations/ differ: $1 vs $2"
}

# 1. One worker and three workers: the same files, the checkpoint included.
start_worker w1 "ipc://$TMP/one.ipc"
master "$TMP/one" "ipc://$TMP/one.ipc" --cmaes-evaluations 240 || fail "CMA-ES on 1 worker: $(tail -3 "$TMP/one.log")"
for i in 1 2 3; do start_worker "w3$i" "ipc://$TMP/three.ipc"; done
master "$TMP/three" "ipc://$TMP/three.ipc" --cmaes-evaluations 240 || fail "CMA-ES on 3 workers"
same_run "$TMP/one" "$TMP/three"
no_errors "$TMP/one.log"; no_errors "$TMP/three.log"
[ "$(wc -l < "$TMP/one/stats.csv")" -eq 21 ] || fail "expected a header and 20 generations of 12 in stats.csv"
pass "CMA-ES on 1 worker and on 3 workers: byte-identical stats.csv, cmaes.csv, best.json, checkpoint and 20 generation files"

# 2. Its genome files re-evaluate to their recorded fitness from the file alone; the best is the
#    best of every generation's.
for file in "$TMP/one/best.json" "$TMP/one/generations/"00{00,07,19}.json; do
  recorded=$(python3 -c 'import json, sys; print(repr(json.load(open(sys.argv[1]))["fitness"]))' "$file")
  again=$("$WORKER" --eval "$file" | python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["fitness"]))')
  [ "$recorded" = "$again" ] || fail "$file: recorded $recorded, re-evaluated $again"
done
best=$(python3 -c 'import csv, sys; print(max(float(r["best"]) for r in csv.DictReader(open(sys.argv[1]))))' "$TMP/one/stats.csv")
python3 -c 'import json, sys; assert abs(json.load(open(sys.argv[1]))["fitness"] - float(sys.argv[2])) < 1e-8' \
  "$TMP/one/best.json" "$best" || fail "best.json is not the best of stats.csv ($best)"
pass "best.json and generation files re-evaluate to their recorded fitness; best.json holds the run's best ($best)"

# 3. Killed (SIGKILL) mid-run and resumed, a worker lost meanwhile: the same files as a run that
#    never stopped.
master "$TMP/whole" "ipc://$TMP/three.ipc" --cmaes-evaluations 600 --steps 2000 || fail "uninterrupted run"
killed_and_resumed "$TMP/killed" stats.csv 8 "ipc://$TMP/three.ipc" "${FLAGS[@]}" --cmaes-evaluations 600 --steps 2000
same_run "$TMP/whole" "$TMP/killed"
pass "killed mid-run (and a worker lost), resumed: the same files as the run that never stopped"

# 4. IPOP: a search that converges restarts with twice the samples. A tolerance wider than any
#    fitness range converges after the 10 generations it looks back on.
master "$TMP/ipop" "ipc://$TMP/three.ipc" --cmaes-tolfun 1e6 --cmaes-restarts 1 --cmaes-evaluations 400 ||
  fail "IPOP run: $(tail -3 "$TMP/ipop.log")"
python3 - "$TMP/ipop/cmaes.csv" <<'PY' || fail "no restart with 24 samples in $(cat "$TMP/ipop/cmaes.csv")"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["lambda"] for r in rows[:11]] == ["12"] * 10 + ["24"], rows
assert rows[-1]["restart"] == "1" and rows[-1]["lambda"] == "24", rows[-1]
PY
pass "IPOP: the converged search restarted with 24 samples"

# 5. Islands of CMA-ES (no migration): island k is byte for byte the single run of seed + k, and
#    a run killed mid-way and resumed is the run never stopped.
ISLANDS=(--islands 3 --migration-interval 0 --cmaes-evaluations 240)
master "$TMP/pool" "ipc://$TMP/three.ipc" "${ISLANDS[@]}" || fail "islands of CMA-ES: $(tail -3 "$TMP/pool.log")"
master "$TMP/seed5" "ipc://$TMP/three.ipc" --cmaes-evaluations 240 --seed 5 || fail "CMA-ES seed 5"
same_run "$TMP/seed5" "$TMP/pool/islands/001"
[ "$(wc -l < "$TMP/pool/islands.csv")" -eq 4 ] || fail "islands.csv: $(cat "$TMP/pool/islands.csv")"
best_island=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["island"])' "$TMP/pool/best.json")
master "$TMP/pool-whole" "ipc://$TMP/three.ipc" --islands 3 --migration-interval 0 --cmaes-evaluations 480 --steps 2000 ||
  fail "uninterrupted islands of CMA-ES"
killed_and_resumed "$TMP/pool-killed" islands/002/stats.csv 6 "ipc://$TMP/three.ipc" "${FLAGS[@]}" \
  --islands 3 --migration-interval 0 --cmaes-evaluations 480 --steps 2000
for k in 000 001 002; do same_run "$TMP/pool-whole/islands/$k" "$TMP/pool-killed/islands/$k"; done
cmp "$TMP/pool-whole/islands.csv" "$TMP/pool-killed/islands.csv" || fail "islands.csv differ"
cmp "$TMP/pool-whole/best.json" "$TMP/pool-killed/best.json" || fail "best.json differ"
pass "3 islands of CMA-ES: island 1 is the single run of seed 5, byte for byte; the best is island $best_island's; killed and resumed: the same files"

# 5b. Islands of CMA-ES with migration: every 3 generations the best 2 samples of each island are
#     injected into the next island's next generation. The first 3 generations are the islands'
#     own (the runs without migration), the rest differ; the same files on 1 worker and on 3, and
#     after a kill and resume.
MIGRATE=(--islands 3 --migration-interval 3 --migrants 2 --cmaes-evaluations 240)
master "$TMP/mig-one" "ipc://$TMP/one.ipc" "${MIGRATE[@]}" || fail "migrating CMA-ES islands: $(tail -3 "$TMP/mig-one.log")"
master "$TMP/mig-three" "ipc://$TMP/three.ipc" "${MIGRATE[@]}" || fail "migrating CMA-ES islands on 3 workers"
for k in 000 001 002; do same_run "$TMP/mig-one/islands/$k" "$TMP/mig-three/islands/$k"; done
diff -r "$TMP/mig-one/migrations" "$TMP/mig-three/migrations" >/dev/null || fail "migrations/ differ"
[ "$(head -4 "$TMP/mig-one/islands/001/stats.csv")" = "$(head -4 "$TMP/pool/islands/001/stats.csv")" ] ||
  fail "generations before the first migration differ from the islands without it"
cmp -s "$TMP/mig-one/islands/001/stats.csv" "$TMP/pool/islands/001/stats.csv" && fail "migration changed nothing"
python3 -c 'import json, sys; m = json.load(open(sys.argv[1])); assert m["to"] == 1 and len(m["migrants"]) == 2, m' \
  "$TMP/mig-one/migrations/0003-from-000.json" || fail "island 0's emigrants at generation 3"
killed_and_resumed "$TMP/mig-killed" islands/002/stats.csv 6 "ipc://$TMP/three.ipc" "${FLAGS[@]}" \
  --islands 3 --migration-interval 3 --migrants 2 --cmaes-evaluations 480 --steps 2000
master "$TMP/mig-whole" "ipc://$TMP/three.ipc" --islands 3 --migration-interval 3 --migrants 2 --cmaes-evaluations 480 \
  --steps 2000 || fail "uninterrupted migrating CMA-ES islands"
for k in 000 001 002; do same_run "$TMP/mig-whole/islands/$k" "$TMP/mig-killed/islands/$k"; done
diff -r "$TMP/mig-whole/migrations" "$TMP/mig-killed/migrations" >/dev/null || fail "migrations/ differ after the kill"
pass "3 islands of CMA-ES with migration: the islands' own until generation 3, then injected migrants; the same files on 1 and 3 workers and after a kill and resume"

# 6. Bad input named, nothing started.
refused "--cmaes-lambda must be 0 (the default) or at least 2" --algorithm cmaes --cmaes-lambda 1
refused "cmaes-sigma0" --algorithm cmaes --cmaes-sigma0 0
refused "--migrants 0 with --migration-interval 3 moves nothing" --algorithm cmaes --islands 2 --migration-interval 3 --migrants 0
refused "algorithm must be one of ga, map-elites, cmaes" --algorithm cma
if timeout 60 "$MASTER" --resume "$TMP/one" --cmaes-sigma0 0.5 >"$TMP/changed.log" 2>&1; then fail "resumed another sigma0"; fi
grep -q "another configuration" "$TMP/changed.log" || fail "no named refusal: $(cat "$TMP/changed.log")"
pass "bad input named: lambda 1, sigma0 0, islands migrating nothing, an unknown algorithm, a resume under another sigma0"
