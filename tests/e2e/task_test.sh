#!/usr/bin/env bash
# A task beyond the paper's end to end: a study file's [task] (a 5-degree slope) runs on a real
# master and workers, its genome files carry the task and re-evaluate from the file alone, the
# task changes the fitness; bumps with the energy fitness too; a wrong task is refused naming its
# key, from the flags and from a study file.
source "$(dirname "$0")/lib.sh"

FLAGS=(--seed 3 --status-bind "" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 "${SHORT_GA[@]}" --generations 4)
recorded() { python3 -c 'import json, sys; print(repr(json.load(open(sys.argv[1]))["fitness"]))' "$1"; }
evaluated() { "$WORKER" --eval "$@" | python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["fitness"]))'; }

# 1. A study file's [task] becomes the master's flags.
cat > "$TMP/uphill.toml" <<'EOF'
controller = "decoupled"
label = "up a 5-degree slope"
flags = []
seeds = ""
lasting = false
[task]
terrain = "slope"
slope_deg = 5.0
EOF
mapfile -t TASK < <("$PYTHON" -c 'import sys; from bipedevo.studies import study_files; print("\n".join(study_files.load(sys.argv[1]).flags))' "$TMP/uphill.toml")
[ "${TASK[*]}" = "--terrain slope --slope-deg 5.0" ] || fail "the study file's task gave the flags: ${TASK[*]}"
pass "a study file's [task] gives the master's flags: ${TASK[*]}"

# 2. It runs on master and workers; the genome files carry the task and re-evaluate to their
#    fitness from the file alone; the same genome on the flat goes elsewhere.
for i in 1 2; do start_worker "w$i" "ipc://$TMP/w.ipc"; done
master "$TMP/uphill" "ipc://$TMP/w.ipc" "${TASK[@]}" || fail "the slope run: $(tail -3 "$TMP/uphill.log")"
no_errors "$TMP/uphill.log"
python3 - "$TMP/uphill/best.json" <<'PY' || fail "best.json does not carry the task"
import json, sys
settings = json.load(open(sys.argv[1]))["settings"]
assert settings["terrain"] == "slope" and settings["slope_deg"] == 5.0, settings
PY
for file in "$TMP/uphill/best.json" "$TMP/uphill/generations/0003.json"; do
  [ "$(recorded "$file")" = "$(evaluated "$file")" ] || fail "$file: recorded $(recorded "$file"), re-evaluated $(evaluated "$file")"
done
flat=$(evaluated "$TMP/uphill/best.json" --terrain flat --slope-deg 0)
[ "$flat" != "$(recorded "$TMP/uphill/best.json")" ] || fail "the slope made no difference ($flat)"
pass "up a 5-degree slope on master + 2 workers: best $(recorded "$TMP/uphill/best.json") re-evaluates from its file alone (flat: $flat)"

# 3. Bumps, the fitness per unit of work and the twist stop off: the same, and the best replays.
master "$TMP/bumps" "ipc://$TMP/w.ipc" --terrain bumps --bump-height-ul 0.02 --fitness distance_per_energy \
  --stop-twisted false || fail "the bumps run: $(tail -3 "$TMP/bumps.log")"
[ "$(recorded "$TMP/bumps/best.json")" = "$(evaluated "$TMP/bumps/best.json")" ] || fail "bumps: best.json does not re-evaluate"
"$WORKER" --eval "$TMP/bumps/best.json" --replay "$TMP/bumps.html" >/dev/null || fail "replay of the bumps run"
pass "bumps with distance_per_energy and the twist stop off: best $(recorded "$TMP/bumps/best.json") re-evaluates from its file alone"

# 4. A wrong task is refused naming its key.
refused 'fitness must be distance or speed or distance_per_energy, got "height"' --fitness height
refused 'bar_height_ul must be in [0, 10], got -0.01' --terrain bars --bar-height-ul -0.01
refused 'slope_deg 40 is steeper than the feet can stand on' --terrain slope --slope-deg 40 --friction-mu 0.5
refused 'slope_deg is set, but it belongs to terrain slope' --slope-deg 5
cat "$TMP/uphill.toml" > "$TMP/colour.toml"
echo 'colour = "red"' >> "$TMP/colour.toml"
mapfile -t WRONG < <("$PYTHON" -c 'import sys; from bipedevo.studies import study_files; print("\n".join(study_files.load(sys.argv[1]).flags))' "$TMP/colour.toml")
refused '--colour' "${WRONG[@]}"
pass "a wrong task is refused naming its key (fitness, bar_height_ul, slope_deg, a study file's unknown colour)"
