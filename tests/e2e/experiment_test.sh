#!/usr/bin/env bash
# A short version of the paper's experiment, end to end through real masters and workers: every
# figure and the report must come out, and the genomes it names must re-run.
source "$(dirname "$0")/lib.sh"
top=$(cd "$(dirname "$0")/../.." && pwd)
# The committed results are written only when asked: a newcomer's command cannot overwrite them.
if "$BIPEDEVO" experiment --docs "$top/data/reproduction" >"$TMP/refused.log" 2>&1; then
  fail "experiment.py wrote into the committed data/reproduction without --into-committed"
fi
grep -q -- "--into-committed" "$TMP/refused.log" || fail "experiment.py's refusal does not name --into-committed"
"$BIPEDEVO" experiment --runs 2 --out "$TMP/runs" --docs "$TMP/docs" \
  --report "$TMP/REPRODUCTION.md" --reeval-steps 600 -- \
  --population 20 --survivors 10 --crossover-pairs 3 --mutated-copies 4 --generations 3 --steps 300 \
  >"$TMP/experiment.log" 2>&1 || { tail -20 "$TMP/experiment.log"; fail "experiment.py"; }
for controller in decoupled global contralateral monolithic; do
  for f in fitness trajectories; do
    [ -s "$TMP/docs/figures/$controller-$f.png" ] || fail "missing $controller-$f.png"
  done
  for seed in 1 2; do
    for f in best.json stats.csv gait.json footprints.png contacts.png phase.png motor.png body.png; do
      [ -s "$TMP/docs/$controller-seed$seed/$f" ] || fail "missing $controller-seed$seed/$f"
    done
    "$WORKER" --eval "$TMP/docs/$controller-seed$seed/best.json" --steps 300 >/dev/null || fail "re-run of $controller $seed"
  done
  ls "$TMP"/docs/figures/$controller-seed*-{body,footprints,contacts,phase,motor}.png >/dev/null || fail "best-run figures"
  gif=$(ls "$TMP"/docs/figures/$controller-seed*-walker.gif) || fail "no walker GIF for $controller"
  frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$gif")
  [ "$frames" -ge 1 ] && [ "$frames" -le 24 ] || fail "$gif has $frames frames (at most 600 steps x 4 ms x 10 fps = 24)"
  grep -q "$(basename "$gif")" "$TMP/REPRODUCTION.md" || fail "the report does not show $(basename "$gif")"
done
grep -q "## Side by side" "$TMP/REPRODUCTION.md" || fail "report has no side-by-side table"
grep -q "runs that walk stably" "$TMP/REPRODUCTION.md" || fail "report has no stability row"
grep -q "## Robustness" "$TMP/REPRODUCTION.md" || fail "report has no robustness table"
[ "$(grep -cE '^\| (decoupled|global|contralateral|monolithic) \| \[' "$TMP/REPRODUCTION.md")" -eq 8 ] ||
  fail "report should list 8 runs"
# Interrupted and run again, it resumes: nothing is redone, the report is the same.
cp "$TMP/REPRODUCTION.md" "$TMP/first.md"
"$BIPEDEVO" experiment --runs 2 --out "$TMP/runs" --docs "$TMP/docs" \
  --report "$TMP/REPRODUCTION.md" --reeval-steps 600 -- \
  --population 20 --survivors 10 --crossover-pairs 3 --mutated-copies 4 --generations 3 --steps 300 \
  >"$TMP/again.log" 2>&1 || fail "second experiment.py"
grep -q "done already" "$TMP/again.log" || fail "finished runs were redone"
diff <(grep '^| decoupled \|^| global ' "$TMP/first.md") <(grep '^| decoupled \|^| global ' "$TMP/REPRODUCTION.md") \
  || fail "the report changed on a second pass"
# python/bipedevo/studies/studies.py re-measures every committed run: the same verdicts as the experiment's own.
cp "$TMP/docs/decoupled-seed1/gait.json" "$TMP/gait-experiment.json"
"$BIPEDEVO" studies --docs "$TMP/docs" --steps 600 --long-steps 900 >"$TMP/studies.log" 2>&1 ||
  { cat "$TMP/studies.log"; fail "studies.py"; }
cmp -s "$TMP/gait-experiment.json" "$TMP/docs/decoupled-seed1/gait.json" ||
  fail "studies.py measured decoupled seed 1 differently from experiment.py"
for controller in decoupled global contralateral monolithic; do
  grep -qE "^\| $controller \| 2 \| [0-2] \| [0-2] \| " "$TMP/docs/studies.md" || fail "studies.md has no $controller row"
done
[ "$(grep -c '^### ' "$TMP/docs/studies.md")" -eq 4 ] || fail "studies.md should detail 4 studies"
pass "short experiment: every figure, the report, re-runnable genomes, resumable; studies.py agrees"

# --as-islands: each controller's seeds as one master run of islands, byte for byte the separate runs.
"$BIPEDEVO" experiment --runs 2 --controllers decoupled,global --as-islands --out "$TMP/isl-runs" \
  --docs "$TMP/isl-docs" --report "$TMP/ISLANDS.md" --reeval-steps 600 -- \
  --population 20 --survivors 10 --crossover-pairs 3 --mutated-copies 4 --generations 3 --steps 300 \
  >"$TMP/islands.log" 2>&1 || { tail -20 "$TMP/islands.log"; fail "experiment.py --as-islands"; }
for controller in decoupled global; do
  [ -d "$TMP/isl-runs/$controller-islands/islands/001" ] || fail "no run of islands for $controller"
  for seed in 1 2; do same_results "$TMP/runs/$controller-seed$seed" "$TMP/isl-runs/$controller-seed$seed"; done
done
# The report's rows without the links to each docs folder and without wall time (which differs by run).
rows() { grep '^| decoupled \|^| global ' "$1" | sed -e 's/([^)]*best\.json)//' -e 's/| [0-9.]* |$/|/'; }
diff <(rows "$TMP/first.md") <(rows "$TMP/ISLANDS.md") || fail "the report of the islands differs from the separate runs'"
pass "--as-islands: each controller's 2 seeds as one run of islands, the same runs and report rows as 2 separate runs"
