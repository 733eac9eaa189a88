#!/usr/bin/env bash
# The Python package as a user installs it: `pip install ./python` into a fresh venv (Debian's numpy,
# matplotlib, zmq and protobuf seen through --system-site-packages, no index: --no-build-isolation)
# from a copy of python/ and proto/ alone, nothing else of the checkout beside them. Then from that
# venv: `bipedevo` and `python -m bipedevo` list the commands; the client, with its wire module
# generated at install, scores a committed genome on a real master and worker to the fitness its
# file records, bit for bit; the study library judges a trace the worker writes; `bipedevo plot`
# draws a committed run; a study command outside a checkout names what it needs.
source "$(dirname "$0")/lib.sh"
top=$(cd "$(dirname "$0")/../.." && pwd)

mkdir -p "$TMP/src"
cp -r "$top/python" "$top/proto" "$TMP/src/"
rm -rf "$TMP/src/python/build" "$TMP/src/python/"*.egg-info "$TMP/src/python/bipedevo/v2/bipedevo_pb2.py"
/usr/bin/python3 -m venv --system-site-packages "$TMP/venv"
"$TMP/venv/bin/pip" install --quiet --no-build-isolation "$TMP/src/python" >"$TMP/pip.log" 2>&1 \
  || { cat "$TMP/pip.log"; fail "pip install ./python into a fresh venv"; }
py="$TMP/venv/bin/python"
where=$(cd "$TMP" && "$py" -c 'import bipedevo, bipedevo.v2.bipedevo_pb2 as pb; print(bipedevo.__file__, pb.__file__)')
case "$where" in
  "$TMP/venv/lib/"*"/site-packages/bipedevo/__init__.py $TMP/venv/lib/"*"/site-packages/bipedevo/v2/bipedevo_pb2.py") ;;
  *) fail "bipedevo imports from elsewhere than the venv: $where" ;;
esac
pass "pip install ./python: bipedevo and its generated wire module import from the venv's site-packages"

(cd "$TMP" && "$TMP/venv/bin/bipedevo" --help) >"$TMP/help.txt" || fail "bipedevo --help"
(cd "$TMP" && "$py" -m bipedevo --help) | cmp -s - "$TMP/help.txt" || fail "python -m bipedevo differs from bipedevo"
for command in study results screen lasting maps plot gait robustness-curve; do
  grep -q "^  $command " "$TMP/help.txt" || fail "bipedevo --help does not list '$command'"
done
if (cd "$TMP" && "$TMP/venv/bin/bipedevo" nonsense) 2>"$TMP/nonsense.err"; then fail "an unknown command was accepted"; fi
grep -q "no command 'nonsense'" "$TMP/nonsense.err" || fail "unknown command: $(cat "$TMP/nonsense.err")"
if (cd "$TMP" && env -u BIPEDEVO_CHECKOUT "$TMP/venv/bin/bipedevo" study list) 2>"$TMP/outside.err"; then
  fail "bipedevo study list ran outside a checkout"
fi
grep -q "not inside a bipedevo checkout" "$TMP/outside.err" || fail "outside a checkout: $(cat "$TMP/outside.err")"
pass "bipedevo and python -m bipedevo list the commands; an unknown command and a study outside a checkout are named"

# The client from the installed package against a real master and worker.
genome="$top/data/reproduction/decoupled-seed1/best.json"
port=$(free_port)
"$MASTER" --serve --bind "ipc://$TMP/workers.ipc" --client-bind "tcp://127.0.0.1:$port" --status-bind "" \
  >"$TMP/master.log" 2>&1 &
PIDS+=($!)
start_worker w1 "ipc://$TMP/workers.ipc"
wait_for grep -q "1 connected" "$TMP/master.log" || fail "the worker did not join"
(cd "$TMP" && timeout 120 "$py" - "tcp://127.0.0.1:$port" "$genome" <<'PY') || fail "the installed client"
import json, sys
from bipedevo.client import Client
genome = json.load(open(sys.argv[2]))
with Client(sys.argv[1], timeout=60) as client:
    got = client.evaluate([genome["genes"]], controller=genome["controller"], steps=genome["evaluation_steps"])[0]
assert repr(got) == repr(genome["fitness"]), (got, genome["fitness"])
PY
pass "the installed client scores decoupled seed 1's best to its recorded fitness, bit for bit"

# The study library from the venv, on a trace the worker writes, and a committed run's figure.
"$WORKER" --eval "$genome" --steps 2000 --trace "$TMP/trace.csv" >/dev/null
(cd "$TMP" && "$TMP/venv/bin/bipedevo" gait "$TMP/trace.csv" --steps 2000 --json) >"$TMP/gait.json" || fail "bipedevo gait"
"$py" - "$TMP/gait.json" <<'PY' || fail "bipedevo gait's verdict on a committed walker"
import json, sys
report = json.load(open(sys.argv[1]))
assert report["walks_stably"] is True and report["alternation"] >= 0.9, report
PY
(cd "$TMP" && "$TMP/venv/bin/bipedevo" plot "$top/data/reproduction/decoupled-seed1" --out "$TMP/run.png") \
  >"$TMP/plot.log" 2>&1 || { cat "$TMP/plot.log"; fail "bipedevo plot"; }
head -c 8 "$TMP/run.png" | od -An -c | grep -q "P   N   G" || fail "bipedevo plot wrote no PNG"
pass "from the venv: bipedevo gait finds a committed walker's stable alternating gait (criterion v1), bipedevo plot draws its run"
