#!/usr/bin/env bash
# bipedevo-dashboard --runs DIR: a folder holding a finished GA run, a finished MAP-Elites run (one
# level down) and a GA run still going, browsed in a real browser (dashboard_runs_test.mjs); then
# hostile requests for what lies outside DIR (.., encoded .., absolute paths, a symbolic link to a
# folder outside, a run's file that is a link out) refused, and nothing outside DIR served.
# bash dashboard_runs_test.sh MASTER WORKER STATUS ROGUE
source "$(dirname "$0")/../e2e/lib.sh"
here=$(cd "$(dirname "$0")" && pwd)
DASHBOARD=$(dirname "$MASTER")/../dashboard/bipedevo-dashboard
SMALL=(--population 20 --survivors 10 --crossover-pairs 3 --mutated-copies 4 --local-threads 1 --status-bind "" --log-level warn)
runs=$TMP/runs
mkdir -p "$runs/maps"
"$MASTER" --seed 1 --generations 8 --steps 800 "${SMALL[@]}" --out "$runs/ga-seed1" || fail "the GA run"
"$MASTER" --seed 2 --algorithm map-elites --map-descriptors duty_factor,knee_angle --map-ranges 0:1,-1.6:0 --map-cells 8 \
  --map-initial-batch 60 --map-batch-size 30 --map-batches 4 --steps 600 --local-threads 1 --status-bind "" --log-level warn \
  --out "$runs/maps/map-seed2" || fail "the MAP-Elites run"
# A run still going while the page looks: long generations, so that the page sees it grow.
"$MASTER" --seed 3 --generations 20000 --steps 2000 "${SMALL[@]}" --out "$runs/live-seed3" >"$TMP/live.log" 2>&1 &
PIDS+=($!)
wait_for test -s "$runs/live-seed3/stats.csv" || fail "the live run wrote no stats.csv"
# What lies outside DIR: a run folder beside it, linked from inside; a run's file linked out.
mkdir -p "$TMP/outside"
cp "$runs/ga-seed1/stats.csv" "$TMP/outside/"
ln -s "$TMP/outside" "$runs/linked"
ln -s /etc/passwd "$runs/ga-seed1/generations/9999.json"

"$DASHBOARD" --runs "$runs" --http-bind 127.0.0.1:0 >"$TMP/dashboard.log" 2>&1 &
PIDS+=($!)
wait_for grep -q "runs of" "$TMP/dashboard.log" || fail "the dashboard did not start: $(cat "$TMP/dashboard.log")"
url=$(grep -o "http://127.0.0.1:[0-9]*/" "$TMP/dashboard.log")
pass "bipedevo-dashboard --runs on ${url}runs"

node "$here/dashboard_runs_test.mjs" "$url" ga-seed1 maps/map-seed2 live-seed3 "${DASHBOARD_SCREENSHOTS:-}"

code() { curl -s -o "$TMP/body" -w "%{http_code}" "$@"; }
[ "$(code "${url}api/runs")" = 200 ] || fail "the list"
grep -q '"linked"' "$TMP/body" && fail "the list shows the linked folder outside: $(cat "$TMP/body")"
grep -q "outside" "$TMP/body" && fail "the list shows a folder outside"
refused() {  # refused QUERY STATUS WORDS: GET /api/QUERY answers STATUS with WORDS in its error
  local status
  status=$(code --path-as-is "${url}api/$1")
  [ "$status" = "$2" ] && grep -q "$3" "$TMP/body" || fail "GET /api/$1: $status $(cat "$TMP/body") (wanted $2, '$3')"
}
refused "run?path=../outside" 403 "'..'"
refused "run?path=%2e%2e%2foutside" 403 "'..'"
refused "run?path=ga-seed1%2f..%2f..%2foutside" 403 "'..'"
refused "run?path=/etc" 403 "absolute"
refused "run?path=%2fetc" 403 "absolute"
refused "run?path=linked" 403 "symbolic link"
refused "run/replay?path=linked&best=1" 403 "symbolic link"
refused "run/replay?path=..&best=1" 403 "'..'"
refused "run/replay?path=ga-seed1&generation=9999" 403 "symbolic link"
refused "run?path=nowhere" 404 "no run folder"
refused "run?path=maps" 404 "not a run folder"
refused "run?path=" 403 "no run named"
refused "run/replay?path=ga-seed1&generation=abc" 400 "generation number"
[ "$(code --path-as-is "${url}../../../etc/passwd")" = 404 ] || [ "$(code --path-as-is "${url}../../../etc/passwd")" = 400 ] \
  || fail "a raw ../ path: $(cat "$TMP/body")"
grep -q "root:" "$TMP/body" && fail "a raw ../ path served /etc/passwd"
[ "$(code "${url}api/run/replay?path=ga-seed1&best=1")" = 200 ] || fail "the GA run's best: $(head -c 300 "$TMP/body")"
[ "$(code "${url}api/run/replay?path=live-seed3&best=1")" = 404 ] && grep -q "not finished" "$TMP/body" \
  || fail "a going run's best: $(cat "$TMP/body")"
[ "$(code "${url}api/status")" = 200 ] && grep -q "browsing --runs" "$TMP/body" || fail "status without a master: $(cat "$TMP/body")"
pass "paths with .., encoded .., absolute, through a link, or a run's linked file: refused naming why; nothing outside served"

"$DASHBOARD" --runs "$TMP/nothing" >/dev/null 2>"$TMP/err" && fail "accepted a missing --runs"
grep -q "is not a folder" "$TMP/err" || fail "bad --runs message: $(cat "$TMP/err")"
pass "a missing --runs folder is named"
echo "dashboard runs: all passed"
