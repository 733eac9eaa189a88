#!/usr/bin/env bash
# bipedevo lasting --run: a study's runs evolved one after another into a runs folder and their
# bests copied to the docs folder; interrupted (SIGTERM to the script), it lets the master end its
# generation, and the same command resumes the run and does the rest, with the same results as
# an uninterrupted call; done runs are not run again; bad input is named.
source "$(dirname "$0")/lib.sh"
LASTING=("$BIPEDEVO" lasting --master "$MASTER" --threads 2)
STUDY=steps5000-push40x2-decoupled
RUN=(--run "$STUDY" --generations 10 --runs "$TMP/runs" --docs "$TMP/docs")

"${LASTING[@]}" --run "$STUDY" --seeds 1 --generations 10 --runs "$TMP/calm-runs" --docs "$TMP/calm" \
  >"$TMP/calm.log" 2>&1 || { cat "$TMP/calm.log"; fail "an uninterrupted call"; }

setsid "${LASTING[@]}" "${RUN[@]}" --seeds 1-2 >"$TMP/first.log" 2>&1 &
PIDS+=($!); first=$!
wait_for rows_at_least "$TMP/runs/$STUDY-seed1/stats.csv" 3 || fail "no progress"
kill -TERM "$first"
code=0; wait "$first" || code=$?
[ "$code" = 130 ] || { cat "$TMP/first.log"; fail "interrupted call exited $code, not 130"; }
grep -q "interrupted; the same command resumes" "$TMP/first.log" || fail "no word on resuming"
[ -f "$TMP/runs/$STUDY-seed1/checkpoint.json" ] || fail "no checkpoint after the interrupt"
[ ! -e "$TMP/runs/$STUDY-seed1/best.json" ] || fail "the interrupted run has a best.json"
[ ! -e "$TMP/runs/$STUDY-seed2" ] || fail "seed 2 started before seed 1 finished"
pgrep -f "$TMP/runs" >/dev/null && fail "a master outlived the interrupted call"
pass "interrupted after $(($(wc -l <"$TMP/runs/$STUDY-seed1/stats.csv") - 1)) generations: exit 130, checkpoint kept"

"${LASTING[@]}" "${RUN[@]}" --seeds 1-2 >"$TMP/second.log" 2>&1 || { cat "$TMP/second.log"; fail "the resuming call"; }
grep -q "$STUDY-seed1: resuming" "$TMP/second.log" || fail "seed 1 not resumed"
for f in best.json stats.csv; do
  cmp -s "$TMP/calm/$STUDY-seed1/$f" "$TMP/docs/$STUDY-seed1/$f" || fail "resumed seed 1's $f differs from the uninterrupted run's"
done
[ -f "$TMP/docs/$STUDY-seed2/best.json" ] || fail "seed 2's best not copied"
pass "resumed: seed 1's best.json and stats.csv identical to an uninterrupted call's; seed 2 done"

"${LASTING[@]}" "${RUN[@]}" --seeds 1-2 >"$TMP/third.log" 2>&1 || fail "the third call"
[ "$(grep -c "finished earlier" "$TMP/third.log")" = 2 ] || { cat "$TMP/third.log"; fail "a done run was run again"; }
pass "done runs not run again"

expect_error() {
  local want=$1; shift
  if "${LASTING[@]}" "$@" >"$TMP/bad.log" 2>&1; then fail "accepted: $*"; fi
  grep -q "$want" "$TMP/bad.log" || { cat "$TMP/bad.log"; fail "no \"$want\" for: $*"; }
}
expect_error "no study 'nope'; the studies: decoupled" --run nope
expect_error "bad seed range '3-1'" --run "$STUDY" --seeds 3-1
expect_error "no master at /nonexistent" --run "$STUDY" --master /nonexistent
expect_error "threads must be at least 1" --run "$STUDY" --threads 0
pass "bad input named"
# The robustness test a study is judged by: a friction under which the biped lasts but treads on the
# spot is not withstood walking (the noise-trained decoupled seed 1 at mu x0.5 covers 2% of its
# distance); one under which it walks is.
ROBUSTNESS="$(dirname "$MASTER")/../tools/bipedevo-robustness"
"$ROBUSTNESS" --eval "$(dirname "$0")/../../data/reproduction/steps5000-noise0.25x3-decoupled-seed1/best.json" \
  >"$TMP/robustness.json" || fail "bipedevo-robustness"
/usr/bin/python3 - "$TMP/robustness.json" <<'PY' || fail "frictions withstood walking"
import json, sys
frictions = {f["friction_mu"]: f for f in json.load(open(sys.argv[1]))["friction"]}
treading, walking = frictions[0.5], frictions[1.1]
assert treading["withstood"] and not treading["withstood_walking"] and treading["distance_fraction"] < 0.5, treading
assert walking["withstood_walking"] and walking["distance_fraction"] >= 0.5, walking
for f in frictions.values():
    assert f["withstood_walking"] == (f["withstood"] and f["distance_fraction"] >= 0.5), f
PY
pass "robustness: treading on the spot is not a friction withstood walking"
echo "lasting run e2e: all passed"
