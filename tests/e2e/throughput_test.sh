#!/usr/bin/env bash
# The performance features end to end, each checked for not changing results:
# the fitness cache (hits counted, resume-consistent, same results as without it), batched
# requests to a multi-threaded worker, --min-workers, and null-evaluation benchmark workers
# (refused by a master without --allow-null-workers).
source "$(dirname "$0")/lib.sh"

# A GA whose crossover children are not mutated: crossing two copies of a converged genotype
# breeds exact duplicates, so the cache has work to do.
GA=(--population 40 --survivors 20 --crossover-pairs 5 --mutated-copies 10 --steps 400 --seed 3
    --mutate-crossover-children false --status-bind "" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000)
run() {  # run OUT ENDPOINT [flags...]
  local out=$1 endpoint=$2; shift 2
  timeout 300 "$MASTER" "${GA[@]}" --out "$out" --bind "$endpoint" "$@" >"$out.log" 2>&1 || fail "run $out"
  no_errors "$out.log"
}

# 1. Cache on (2 workers) vs off (in-process): same populations and fitnesses, fewer evaluations.
start_worker w1 "ipc://$TMP/c.ipc"
start_worker w2 "ipc://$TMP/c.ipc"
run "$TMP/cached" "ipc://$TMP/c.ipc" --generations 25 --min-workers 2
run "$TMP/uncached" "ipc://$TMP/u.ipc" --generations 25 --local-threads 2 --fitness-cache false
hits=$(awk -F, 'NR > 1 {h += $7} END {print h + 0}' "$TMP/cached/stats.csv")
evals=$(awk -F, 'NR > 1 {e += $6} END {print e + 0}' "$TMP/cached/stats.csv")
all=$(awk -F, 'NR > 1 {e += $6} END {print e + 0}' "$TMP/uncached/stats.csv")
[ "$hits" -gt 0 ] || fail "no cache hits in a run that breeds duplicates"
[ $((evals + hits)) -eq "$all" ] || fail "evaluations $evals + hits $hits != $all evaluations without the cache"
cmp <(cut -d, -f1-5,8- "$TMP/cached/stats.csv") <(cut -d, -f1-5,8- "$TMP/uncached/stats.csv") ||
  fail "the cache changed the statistics"
cmp "$TMP/cached/best.json" "$TMP/uncached/best.json" || fail "the cache changed best.json"
diff -r "$TMP/cached/generations" "$TMP/uncached/generations" >/dev/null || fail "the cache changed generations/"
grep -q "2 workers connected" "$TMP/cached.log" || fail "--min-workers 2 did not wait for both"
pass "fitness cache: $hits hits saved $hits of $all evaluations; results identical to a run without it"

# 2. Resume: stopped at generation 10, then SIGKILLed mid-generation after more, resumed to 25:
#    identical, cache hits included (the cache file is cut back to the checkpoint's mark).
run "$TMP/resumed" "ipc://$TMP/c.ipc" --generations 10
"$MASTER" --resume "$TMP/resumed" --generations 25 >"$TMP/resumed-2.log" 2>&1 &
PIDS+=($!); killed=$!
wait_for rows_at_least "$TMP/resumed/stats.csv" 14 || fail "no progress after resume"
kill -9 "$killed"; wait "$killed" 2>/dev/null || true
rows_at_least "$TMP/resumed/stats.csv" 26 && fail "the run ended before the kill"
timeout 300 "$MASTER" --resume "$TMP/resumed" --generations 25 >"$TMP/resumed-3.log" 2>&1 || fail "final resume"
no_errors "$TMP/resumed-3.log"
same_results "$TMP/cached" "$TMP/resumed"
pass "stopped, resumed, killed and resumed again: identical results and cache hits"

# 3. One worker, 2 threads, a wide window (batched requests): identical.
start_worker wt "ipc://$TMP/t.ipc" --threads 2 --window 8
run "$TMP/batched" "ipc://$TMP/t.ipc" --generations 25
same_results "$TMP/cached" "$TMP/batched"
pass "batched requests to a 2-thread worker with window 8: identical results"

# 4. Null-evaluation workers: refused by default; admitted with --allow-null-workers, here 16
#    connections from one process.
start_worker null "ipc://$TMP/n.ipc" --null-evaluation --connections 16 --window 32
"$MASTER" "${GA[@]}" --out "$TMP/refused" --bind "ipc://$TMP/n.ipc" --generations 2 >"$TMP/refused.log" 2>&1 &
PIDS+=($!); refusing=$!
wait_for grep -q "refused hello from .*null-evaluation benchmark worker" "$TMP/refused.log" ||
  fail "a master without --allow-null-workers did not refuse a null worker"
rows_at_least "$TMP/refused/stats.csv" 2 && fail "a master evolved on null results without --allow-null-workers"
kill "$refusing"; wait "$refusing" 2>/dev/null || true
run "$TMP/null" "ipc://$TMP/n.ipc" --generations 5 --allow-null-workers --min-workers 16 --population 2000 \
  --survivors 1000 --crossover-pairs 250 --mutated-copies 500
grep -q "16 workers connected" "$TMP/null.log" || fail "16 null connections expected"
rows_at_least "$TMP/null/stats.csv" 6 || fail "null-evaluation run incomplete"
pass "null-evaluation workers refused by default; 16 connections from one process serve a population of 2000"
echo "throughput e2e: all passed"
