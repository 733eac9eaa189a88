# Helpers for the end-to-end tests: start real processes, always reap them, fail loudly.
set -euo pipefail

MASTER=$1
WORKER=$2
STATUS=$3
# The Python package of this build (build/venv): its interpreter and its command.
PYTHON=$(dirname "$(dirname "$MASTER")")/venv/bin/python
BIPEDEVO=$(dirname "$(dirname "$MASTER")")/venv/bin/bipedevo
TMP=$(mktemp -d /tmp/bipedevo-e2e.XXXXXX)
PIDS=()

cleanup() {
  for pid in "${PIDS[@]}"; do kill -9 "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do wait "$pid" 2>/dev/null || true; done
  if [ "${KEEP_TMP:-0}" = 1 ]; then echo "kept $TMP"; else rm -rf "$TMP"; fi
}
trap cleanup EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }
pass() { echo "ok: $*"; }

# start_worker NAME ENDPOINT [flags...]: a worker in the background, its log in $TMP/NAME.log
start_worker() {
  local name=$1 endpoint=$2; shift 2
  # No `timeout` wrapper: a SIGKILL must reach the worker itself; --max-runtime-s bounds it.
  "$WORKER" --connect "$endpoint" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 \
    --reconnect-max-ms 500 --max-runtime-s 300 "$@" >"$TMP/$name.log" 2>&1 &
  PIDS+=($!)
  LAST_PID=$!
}

# A short run's GA flags: population 20 = 10 kept + 3 crossings (6) + 4 copies.
SHORT_GA=(--population 20 --survivors 10 --crossover-pairs 3 --mutated-copies 4 --steps 500)

# wait_for CMD...: retries every 20 ms for up to 60 s
wait_for() {
  for _ in $(seq 1 3000); do
    if "$@" >/dev/null 2>&1; then return 0; fi
    sleep 0.02
  done
  return 1
}

# rows_at_least FILE N: FILE exists with at least N lines
rows_at_least() { [ -f "$1" ] && [ "$(wc -l < "$1")" -ge "$2" ]; }

# master OUT ENDPOINT [flags...]: a master with the test's FLAGS, in the foreground, bounded by
# timeout, its log in OUT.log (a test with other needs defines its own).
master() {
  local out=$1 endpoint=$2; shift 2
  timeout 120 "$MASTER" "${FLAGS[@]}" --out "$out" --bind "$endpoint" "$@" >"$out.log" 2>&1
}

# killed_and_resumed OUT TABLE ROWS ENDPOINT [master flags...]: a master run into OUT on the
# workers at ENDPOINT, SIGKILLed once OUT/TABLE has ROWS lines (the last worker started is
# killed with it), then one new worker started there and OUT resumed to the end. The caller
# compares OUT with a run never stopped.
killed_and_resumed() {
  local out=$1 table=$2 rows=$3 endpoint=$4; shift 4
  "$MASTER" "$@" --out "$out" --bind "$endpoint" >"$out.log" 2>&1 &
  PIDS+=($!)
  local victim=$!
  wait_for rows_at_least "$out/$table" "$rows" || fail "the run never wrote $rows lines of $table"
  kill -9 "$LAST_PID"  # a worker, too
  kill -9 "$victim"; wait "$victim" 2>/dev/null || true
  [ ! -f "$out/best.json" ] || fail "the run finished before it was killed: make it longer"
  start_worker "$(basename "$out")-after" "$endpoint"
  timeout 120 "$MASTER" --resume "$out" >"$out.resumed.log" 2>&1 || fail "resume: $(tail -3 "$out.resumed.log")"
}

# refused WHY FLAGS...: the master exits non-zero naming WHY
refused() {
  local why=$1; shift
  if "$MASTER" --out "$TMP/bad" --local-threads 1 "$@" >"$TMP/bad.log" 2>&1; then fail "accepted: $*"; fi
  grep -qF -- "$why" "$TMP/bad.log" || fail "no \"$why\" in: $(cat "$TMP/bad.log")"
}

# No error lines in a log (the house rule for tests).
no_errors() {
  if grep -E '\[(error|critical)\]' "$1"; then fail "error lines in $1"; fi
}

same_results() {
  cmp "$1/stats.csv" "$2/stats.csv" || fail "stats.csv differ: $1 vs $2"
  cmp "$1/best.json" "$2/best.json" || fail "best.json differ: $1 vs $2"
  diff -r "$1/generations" "$2/generations" >/dev/null || fail "generations/ differ: $1 vs $2"
}

# same_islands A B: every file of two runs of islands that is a function of seed and configuration.
same_islands() {
  cmp "$1/stats.csv" "$2/stats.csv" || fail "stats.csv differ: $1 vs $2"
  cmp "$1/best.json" "$2/best.json" || fail "best.json differ: $1 vs $2"
  diff -r "$1/migrations" "$2/migrations" >/dev/null || fail "migrations/ differ: $1 vs $2"
  for island in "$1"/islands/*; do same_results "$island" "$2/islands/$(basename "$island")"; done
}

# free_port: a TCP port on 127.0.0.1 that nothing listens on now.
free_port() {
  local port
  for _ in $(seq 1 100); do
    port=$((20000 + RANDOM % 30000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then echo "$port"; return 0; fi
  done
  return 1
}
