#!/usr/bin/env bash
# A body from a URDF file travels with the work: a master evolving on it (--body) sends it to real
# workers, whose results equal in-process evaluation's; config.json and the genome files record the
# body; a resume needs no file and refuses another body; --eval refuses a genome whose body it is
# not given; bad --body files are named.
source "$(dirname "$0")/lib.sh"

TOP=$(cd "$(dirname "$0")/../.." && pwd)
GENOME="$TOP/data/reproduction/steps5000-push40worst2resampled-decoupled-seed1/best.json"
# The paper's biped with heavier, box-shaped feet: another body of the same topology.
"$WORKER" --export-urdf "$GENOME" > "$TMP/biped.urdf"
python3 - "$TMP/biped.urdf" "$TMP/boxfeet.urdf" <<'EOF'
import sys
text = open(sys.argv[1]).read()
foot = '<geometry><cylinder radius="0.40000000000000002" length="0.80000000000000004"/>'
assert text.count(foot) == 2, "the exported biped's feet are not where this test expects them"
text = text.replace(foot, '<geometry><box size="0.8 0.8 1.2"/>').replace('<robot name="paper-biped">', '<robot name="box-feet">')
open(sys.argv[2], "w").write(text)
EOF

FLAGS=(--seed 5 --status-bind "" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 "${SHORT_GA[@]}"
       --body "$TMP/boxfeet.urdf")

# 1. Two real workers and in-process threads: the same run on the body.
start_worker w1 "ipc://$TMP/body.ipc"
start_worker w2 "ipc://$TMP/body.ipc"
timeout 120 "$MASTER" "${FLAGS[@]}" --generations 3 --out "$TMP/workers" --bind "ipc://$TMP/body.ipc" \
  >"$TMP/workers.log" 2>&1 || fail "a run on the body with workers: $(tail -3 "$TMP/workers.log")"
timeout 120 "$MASTER" "${FLAGS[@]}" --generations 3 --out "$TMP/local" --local-threads 2 \
  >"$TMP/local.log" 2>&1 || fail "a run on the body in-process: $(tail -3 "$TMP/local.log")"
same_results "$TMP/workers" "$TMP/local"
no_errors "$TMP/workers.log"
timeout 120 "$MASTER" --seed 5 --status-bind "" "${SHORT_GA[@]}" --generations 3 --out "$TMP/biped" --local-threads 2 \
  >"$TMP/biped.log" 2>&1 || fail "the same run on the paper's biped"
cmp -s "$TMP/workers/stats.csv" "$TMP/biped/stats.csv" && fail "the body changed nothing: the run walked the paper's biped"
pass "a run on a URDF body: 2 workers and 2 threads byte-identical, and not the paper's biped's run"

# 2. What the run records: config.json the body (name, digest, text), each genome file its name and digest.
python3 - "$TMP/workers" <<'EOF' || fail "the run does not record its body"
import json, sys
config = json.load(open(sys.argv[1] + "/config.json"))
best = json.load(open(sys.argv[1] + "/best.json"))
assert config["body"]["name"] == "box-feet" and len(config["body"]["digest"]) == 16, config["body"]
assert "<box size=" in config["body"]["urdf"]
assert best["body"] == {"name": "box-feet", "digest": config["body"]["digest"]}, best.get("body")
EOF
grep -q '"body"' "$TMP/biped/config.json" && fail "a run on the paper's biped records a body"
pass "config.json records the body's name, digest and text; best.json its name and digest; a biped run none"

# 3. --eval: refused without the body, or with another, naming it; with it, the recorded fitness.
out=$("$WORKER" --eval "$TMP/workers/best.json" 2>&1) && fail "--eval without the body: $out"
grep -q "was evolved on the body 'box-feet' (digest [0-9a-f]*): give its URDF file with --body" <<<"$out" \
  || fail "--eval without the body says: $out"
out=$("$WORKER" --eval "$TMP/workers/best.json" --body "$TMP/biped.urdf" 2>&1) && fail "--eval on another body: $out"
grep -q "is another body, digest" <<<"$out" || fail "--eval on another body says: $out"
recorded=$(python3 -c 'import json, sys; print(repr(json.load(open(sys.argv[1]))["fitness"]))' "$TMP/workers/best.json")
again=$("$WORKER" --eval "$TMP/workers/best.json" --body "$TMP/boxfeet.urdf" | python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["fitness"]))')
[ "$recorded" = "$again" ] || fail "best.json on its body: recorded $recorded, re-evaluated $again"
pass "--eval refuses a genome without its body or on another, naming it; on its body, its recorded fitness"

# 4. Resumed with no file (config.json holds the body): the run of an uninterrupted one; another body refused.
timeout 120 "$MASTER" "${FLAGS[@]}" --generations 5 --out "$TMP/whole" --local-threads 2 >"$TMP/whole.log" 2>&1 \
  || fail "an uninterrupted 5-generation run: $(tail -3 "$TMP/whole.log")"
mv "$TMP/boxfeet.urdf" "$TMP/boxfeet-moved.urdf"
timeout 120 "$MASTER" --resume "$TMP/local" --generations 5 --local-threads 2 >"$TMP/resumed.log" 2>&1 \
  || fail "resume of a body run: $(tail -3 "$TMP/resumed.log")"
same_results "$TMP/local" "$TMP/whole"
out=$(timeout 60 "$MASTER" --resume "$TMP/local" --generations 6 --local-threads 2 --body "$TMP/biped.urdf" 2>&1) \
  && fail "a resume on another body ran"
grep -q "its checkpoint was made under another configuration.*and body" <<<"$out" || fail "a resume on another body says: $out"
pass "resumed with no URDF file: the uninterrupted run's files; resumed on another body: refused"

# 5. Bad input named at the flag.
echo "<robot name=\"x\"><link name=\"a\">" > "$TMP/broken.urdf"
out=$("$MASTER" --body "$TMP/broken.urdf" --local-threads 1 --out "$TMP/broken" 2>&1) && fail "a broken URDF ran"
grep -q "broken.urdf: not XML" <<<"$out" || fail "a broken URDF says: $out"
out=$("$MASTER" --body "$TMP/none.urdf" --local-threads 1 --out "$TMP/none" 2>&1) && fail "a missing URDF ran"
grep -q "none.urdf: cannot be read" <<<"$out" || fail "a missing URDF says: $out"
pass "a broken or missing --body file refused, named"

# 6. A body of two pairs of legs (the committed quadruped) on real workers: the in-process run's
# files, its genome length from the body, its genomes evaluated (and described) on it only.
QUAD="$TOP/docs/bodies/quadruped.urdf"
QFLAGS=(--seed 2 --status-bind "" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 "${SHORT_GA[@]}" --body "$QUAD")
start_worker w3 "ipc://$TMP/quad.ipc"
start_worker w4 "ipc://$TMP/quad.ipc"
for c in decoupled contralateral; do
  timeout 120 "$MASTER" "${QFLAGS[@]}" --controller "$c" --generations 3 --out "$TMP/quad-$c" --bind "ipc://$TMP/quad.ipc" \
    >"$TMP/quad-$c.log" 2>&1 || fail "a $c run on the quadruped with workers: $(tail -3 "$TMP/quad-$c.log")"
  timeout 120 "$MASTER" "${QFLAGS[@]}" --controller "$c" --generations 3 --out "$TMP/quad-$c-local" --local-threads 2 \
    >"$TMP/quad-$c-local.log" 2>&1 || fail "a $c run on the quadruped in-process: $(tail -3 "$TMP/quad-$c-local.log")"
  same_results "$TMP/quad-$c" "$TMP/quad-$c-local"
  no_errors "$TMP/quad-$c.log"
done
python3 - "$TMP/quad-decoupled/best.json" "$TMP/quad-contralateral/best.json" <<'EOF2' || fail "the quadruped's genomes"
import json, sys
for path, genes in zip(sys.argv[1:], (117, 149)):
    best = json.load(open(path))
    assert len(best["genes"]) == genes, (path, len(best["genes"]))
    assert best["body"]["name"] == "quadruped", best["body"]
EOF2
recorded=$(python3 -c 'import json, sys; print(repr(json.load(open(sys.argv[1]))["fitness"]))' "$TMP/quad-decoupled/best.json")
again=$("$WORKER" --eval "$TMP/quad-decoupled/best.json" --body "$QUAD" | python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["fitness"]))')
[[ "$again" == "$recorded" ]] || fail "a quadruped best re-evaluated: $again, recorded $recorded"
described=$("$WORKER" --describe "$TMP/quad-decoupled/best.json" --body "$QUAD")
grep -q '"front_left_knee"' <<<"$described" || fail "--describe --body does not name the quadruped's legs"
out=$("$WORKER" --eval "$TMP/quad-decoupled/best.json" 2>&1) && fail "a quadruped genome ran on the paper's biped: $out"
grep -q "was evolved on the body 'quadruped'" <<<"$out" || fail "a quadruped genome without its body says: $out"
out=$("$WORKER" --export-urdf "$TMP/quad-decoupled/best.json" 2>&1) && fail "--export-urdf of a quadruped genome: $out"
out=$("$MASTER" --body "$QUAD" --controller monolithic --local-threads 1 --out "$TMP/quad-mono" 2>&1) && fail "a monolithic quadruped ran"
grep -q "the monolithic controller drives the paper's biped only" <<<"$out" || fail "a monolithic quadruped says: $out"
out=$("$MASTER" --body "$QUAD" --algorithm map-elites --local-threads 1 --out "$TMP/quad-map" 2>&1) && fail "a MAP-Elites quadruped ran"
grep -q "the gait descriptors are a biped's" <<<"$out" || fail "a MAP-Elites quadruped says: $out"
pass "the quadruped: 2 workers and 2 threads byte-identical (decoupled, contralateral), 117 / 149 genes, evaluated and described on its body only; monolithic and MAP-Elites refused"

# 7. A robot as its maker ships it (the Unitree A1's URDF, unchanged: docs/bodies/unitree-a1): real
# workers evolve it as threads do, its best re-evaluates on it, and it replays with its shapes.
A1="$TOP/docs/bodies/unitree-a1/a1.urdf"
AFLAGS=(--seed 3 --status-bind "" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 "${SHORT_GA[@]}" --body "$A1")
start_worker w5 "ipc://$TMP/a1.ipc"
start_worker w6 "ipc://$TMP/a1.ipc"
timeout 120 "$MASTER" "${AFLAGS[@]}" --generations 3 --out "$TMP/a1" --bind "ipc://$TMP/a1.ipc" >"$TMP/a1.log" 2>&1 ||
  fail "a run on the A1 with workers: $(tail -3 "$TMP/a1.log")"
timeout 120 "$MASTER" "${AFLAGS[@]}" --generations 3 --out "$TMP/a1-local" --local-threads 2 >"$TMP/a1-local.log" 2>&1 ||
  fail "a run on the A1 in-process: $(tail -3 "$TMP/a1-local.log")"
same_results "$TMP/a1" "$TMP/a1-local"
no_errors "$TMP/a1.log"
recorded=$(python3 -c 'import json, sys; print(repr(json.load(open(sys.argv[1]))["fitness"]))' "$TMP/a1/best.json")
again=$("$WORKER" --eval "$TMP/a1/best.json" --body "$A1" --replay "$TMP/a1.html" |
  python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["fitness"]))')
[[ "$again" == "$recorded" ]] || fail "the A1's best re-evaluated: $again, recorded $recorded"
python3 - "$TMP/a1.html" "$TMP/a1/config.json" <<'EOF2' || fail "the A1's replay or record"
import base64, json, re, struct, sys
html = open(sys.argv[1]).read()
payload = base64.b64decode(re.search(r'<script id="replay-data" type="application/octet-stream">([^<]*)</script>', html)[1])
header = json.loads(payload[4:4 + struct.unpack_from("<I", payload)[0]])
assert header["legs"] == ["front_left", "front_right", "hind_left", "hind_right"], header["legs"]
assert sum(shape["foot"] for shape in header["shapes"]) == 4, "the replay should draw four feet"
assert header["bodies"] == 13, f"the A1 is 13 bodies (a trunk and 3 per leg), not {header['bodies']}"
body = json.load(open(sys.argv[2]))["body"]
assert body["name"] == "a1" and 'joint_angles="urdf"' in body["urdf"], body["name"]
EOF2
named=$("$WORKER" --eval "$TMP/a1/best.json" --body "$A1" --feet RR_foot,FL_foot,RL_foot,FR_foot |
  python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["fitness"]))')
[[ "$named" == "$recorded" ]] || fail "the A1's feet named with --feet: $named, recorded $recorded"
out=$("$MASTER" --feet a,b --local-threads 1 --out "$TMP/feet" 2>&1) && fail "--feet without --body ran"
grep -q "\-\-feet names the feet of a --body file, and none is given" <<<"$out" || fail "--feet without --body says: $out"
out=$("$MASTER" --body-units 2,1 --local-threads 1 --out "$TMP/units" 2>&1) && fail "--body-units without --body ran"
grep -q "\-\-body-units gives the units of a --body file, and none is given" <<<"$out" || fail "--body-units without --body says: $out"
out=$("$WORKER" --eval "$TMP/a1/best.json" --body "$A1" --body-units inches 2>&1) && fail "--body-units inches ran"
grep -q 'body-units must be "si" or LENGTH,MASS' <<<"$out" || fail "--body-units inches says: $out"
# The A1 in millimetres is another body: refused for a genome evolved on the A1 in metres.
out=$("$WORKER" --eval "$TMP/a1/best.json" --body "$A1" --body-units 0.001,1 2>&1) && fail "the A1 in millimetres ran its genome"
grep -q "digest" <<<"$out" || fail "the A1 in millimetres says: $out"
pass "the Unitree A1 as shipped: 2 workers and 2 threads byte-identical, its best re-evaluates on it (its feet found or named with --feet), a replay with its four feet"

# 8. A humanoid as its maker ships it (the Unitree H1's URDF, unchanged: docs/bodies/unitree-h1): legs
# of five joints, its torso and arms held; real workers and threads the same run, its best
# re-evaluates, --describe lays the genome out from the body, the replay and the trace name its ten
# joints.
H1="$TOP/docs/bodies/unitree-h1/h1.urdf"
HFLAGS=(--seed 2 --status-bind "" --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 "${SHORT_GA[@]}" --body "$H1")
start_worker w7 "ipc://$TMP/h1.ipc"
start_worker w8 "ipc://$TMP/h1.ipc"
timeout 120 "$MASTER" "${HFLAGS[@]}" --controller contralateral --generations 3 --out "$TMP/h1" --bind "ipc://$TMP/h1.ipc" >"$TMP/h1.log" 2>&1 ||
  fail "a run on the H1 with workers: $(tail -3 "$TMP/h1.log")"
timeout 120 "$MASTER" "${HFLAGS[@]}" --controller contralateral --generations 3 --out "$TMP/h1-local" --local-threads 2 >"$TMP/h1-local.log" 2>&1 ||
  fail "a run on the H1 in-process: $(tail -3 "$TMP/h1-local.log")"
same_results "$TMP/h1" "$TMP/h1-local"
no_errors "$TMP/h1.log"
recorded=$(python3 -c 'import json, sys; print(repr(json.load(open(sys.argv[1]))["fitness"]))' "$TMP/h1/best.json")
again=$("$WORKER" --eval "$TMP/h1/best.json" --body "$H1" --replay "$TMP/h1.html" --trace "$TMP/h1.csv" |
  python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["fitness"]))')
[[ "$again" == "$recorded" ]] || fail "the H1's best re-evaluated: $again, recorded $recorded"
"$WORKER" --describe "$TMP/h1/best.json" --body "$H1" >"$TMP/h1-describe.json" || fail "--describe on the H1"
python3 - "$TMP/h1.html" "$TMP/h1.csv" "$TMP/h1-describe.json" <<'EOF2' || fail "the H1's replay, trace or description"
import base64, csv, json, re, struct, sys
html = open(sys.argv[1]).read()
payload = base64.b64decode(re.search(r'<script id="replay-data" type="application/octet-stream">([^<]*)</script>', html)[1])
length = struct.unpack_from("<I", payload)[0]
header = json.loads(payload[4:4 + length])
assert header["legs"] == ["left", "right"] and header["bodies"] == 11, (header["legs"], header["bodies"])
assert len(header["joint_names"]) == 10 and header["joint_names"][3] == "left knee joint", header["joint_names"]
assert header["stride"] == 1 + 7 * 11 + (1 + 2 * 5) * 2, header["stride"]
assert header["offsets"]["motor"] == header["offsets"]["angle"] + 10, header["offsets"]
frames = (len(payload) - (4 + length + 3) // 4 * 4) // 4 // header["stride"]
assert frames > 10, frames
columns = next(csv.reader(open(sys.argv[2])))
assert "right_ankle_joint" in columns and "right_ankle_joint_motor" in columns and "left_hip_yaw_joint_target" in columns, columns
layout = json.load(open(sys.argv[3]))["layout"]
assert (layout["leg_joints"], layout["inputs"], layout["outputs"]) == (5, 6, 5) and json.load(open(sys.argv[3]))["genes"] == 98, layout
EOF2
pass "the Unitree H1 as shipped: legs of five joints, 2 workers and 2 threads byte-identical, its best re-evaluates, its replay, trace and layout name and drive ten joints"
