#!/usr/bin/python3
"""The evaluation service from Python clients, against a real master and real workers.

Driven by client_service_test.sh, which starts the master (--serve) and two workers and passes:
  CLIENT_ENDPOINT STATUS_ENDPOINT WORKER_BINARY STATUS_BINARY VICTIM_PID TMP CACHED_ENDPOINT
(the first master runs with --fitness-cache false, so that a repeated batch is evaluated again;
the second, on CACHED_ENDPOINT, with the cache)
Checks, each printed as "ok: ..." (any failure raises and exits non-zero):
  two clients at once with different settings, served fairly and bit-identical to --eval;
  a worker SIGKILLed mid-batch changes no result; a client SIGKILLed mid-batch has its leases
  cancelled while another client is served; hostile messages are refused with a reason; the
  cache; gait descriptors; MAP-Elites from Python building the master's archive; a body from a URDF
  file (the quadruped), bit for bit.
"""

import json
import os
import random
import signal
import subprocess
import sys
import threading
import time

import zmq

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.join(HERE, "..", "..")
import bipedevo.client
from bipedevo.client import BatchRefused, Client, MasterUnreachable, check_genomes, pb

client_endpoint, status_endpoint, worker_binary, status_binary, victim_pid, tmp, cached_endpoint = sys.argv[1:8]
victim_pid = int(victim_pid)


def ok(what):
    print("ok:", what, flush=True)


def near(genes, rng, spread):
    return [min(1.0, max(-1.0, g + rng.uniform(-spread, spread))) for g in genes]


with open(os.path.join(TOP, "data", "reproduction", "decoupled-seed1", "best.json")) as f:
    WALKER = json.load(f)["genes"]
with open(os.path.join(TOP, "data", "reproduction", "global-seed1", "best.json")) as f:
    GLOBAL_WALKER = json.load(f)["genes"]


def eval_file(genes, controller, steps, model):
    """bipedevo-worker --eval of one genome: the reference, bit for bit."""
    path = os.path.join(tmp, "genome.json")
    with open(path, "w") as f:
        json.dump({"controller": controller, "genes": genes, "evaluation_steps": steps, "settings": model}, f)
    out = subprocess.run([worker_binary, "--eval", path, "--steps", str(steps)], check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def same_as_eval(genomes, results, controller, steps, model, sample, label):
    for k in sample:
        ref = eval_file(genomes[k], controller, steps, model)
        r = results[k]
        assert (r.fitness, r.steps, r.stop) == (ref["fitness"], ref["steps"], ref["stop"]), \
            f"{label}: genome {k}: service {r} vs --eval {ref}"


def status():
    out = subprocess.run([status_binary, "--connect", status_endpoint, "--json"], check=True, capture_output=True,
                         text=True, timeout=10).stdout
    return json.loads(out)


rng = random.Random(11)

# 1. Two clients at once, each with its own settings: a large batch and, started while it runs, a
#    small one. The small one is served before the large one ends (owners take turns), and every
#    result is what --eval computes.
big = [near(WALKER, rng, 0.03) for _ in range(300)]
small = [near(GLOBAL_WALKER, rng, 0.03) for _ in range(16)]
small_model = {"friction_mu": 0.8}
done = {}


def run_big():
    with Client(client_endpoint, timeout=20) as c:
        done["big"] = c.evaluate_results(big, "decoupled", 1500)
        done["big_end"] = time.monotonic()


thread = threading.Thread(target=run_big)
thread.start()
time.sleep(0.5)
with Client(client_endpoint, timeout=20) as c:
    done["small"] = c.evaluate_results(small, "global", 1200, **small_model)
    done["small_end"] = time.monotonic()
thread.join()
assert "big" in done, "the large batch's client failed"
assert done["small_end"] < done["big_end"], "the small batch waited for the large one"
same_as_eval(big, done["big"], "decoupled", 1500, {}, [0, 1, 150, 299], "large batch")
same_as_eval(small, done["small"], "global", 1200, small_model, range(len(small)), "small batch")
walked = sum(1 for r in done["big"] if r.stop == "completed")
ok(f"two clients at once (300 decoupled genomes at 1500 steps, {walked} walk it out; 16 global genomes at "
   f"1200 steps with friction_mu 0.8): the small batch finished {done['big_end'] - done['small_end']:.1f} s "
   "before the large one; results equal bipedevo-worker --eval bit for bit")

# 2. The same genomes again, with a worker SIGKILLed mid-batch: the same results.
again = {}


def run_again():
    with Client(client_endpoint, timeout=20) as c:
        again["big"] = c.evaluate_results(big, "decoupled", 1500)


thread = threading.Thread(target=run_again)
thread.start()
time.sleep(1.0)
os.kill(victim_pid, signal.SIGKILL)
thread.join()
assert again["big"] == done["big"], "results changed after a worker was killed"
ok("a worker SIGKILLed mid-batch: all 300 results identical to the undisturbed batch")

# 3. A client SIGKILLed mid-batch: its leases are cancelled, another client is served meanwhile.
doomed = subprocess.Popen([sys.executable, "-c", f"""
import sys, random
from bipedevo.client import Client
rng = random.Random(5)
genes = {WALKER!r}
genomes = [[min(1.0, max(-1.0, g + rng.uniform(-0.03, 0.03))) for g in genes] for _ in range(3000)]
with Client({client_endpoint!r}) as c:
    print("sending", flush=True)
    c.evaluate(genomes, "decoupled", 2000)
"""], stdout=subprocess.PIPE, text=True)
assert doomed.stdout.readline().strip() == "sending"
deadline = time.monotonic() + 20
while status()["evaluations_queued"] < 100:
    assert time.monotonic() < deadline, "the doomed client's batch never queued"
    time.sleep(0.05)
doomed.kill()
doomed.wait()
with Client(client_endpoint, timeout=20) as c:
    other = c.evaluate_results(small, "global", 1200, **small_model)
assert other == done["small"], "another client's results changed"
deadline = time.monotonic() + 20
while True:
    s = status()
    if s["evaluations_queued"] == 0 and s["evaluations_in_flight"] == 0:
        break
    assert time.monotonic() < deadline, f"the killed client's leases were not cancelled: {s}"
    time.sleep(0.1)
done_then = s["evaluations_done"]
time.sleep(1.0)
assert status()["evaluations_done"] == done_then, "evaluations went on after the cancellation"
ok("a client SIGKILLed with 3000 genomes in flight: its batches cancelled (nothing queued or in flight, "
   "no evaluation after), another client served meanwhile with unchanged results")

# 4. Hostile input on the client socket: each refused with a reason; the master keeps serving.
ctx = zmq.Context.instance()
raw = ctx.socket(zmq.DEALER)
raw.linger = 0
raw.connect(client_endpoint)


def ask(payload):
    raw.send(payload)
    assert raw.poll(5000), "no answer to a hostile message"
    return pb.Envelope.FromString(raw.recv())


def batch(count, genes, controller="decoupled", steps=100, model_json="", batch_id=1):
    e = pb.Envelope(protocol_version=2)
    b = e.client_batch
    b.batch_id, b.controller, b.steps, b.model_json, b.genome_count = batch_id, controller, steps, model_json, count
    b.genes.extend(genes)
    return e.SerializeToString()


def refused(payload, expect):
    reply = ask(payload)
    kind = reply.WhichOneof("body")
    why = reply.reject.reason if kind == "reject" else reply.client_reply.error
    assert expect in why, f"expected a refusal naming {expect!r}, got {kind}: {why!r}"
    return why


cases = [
    (b"\x00garbage\xff" * 10, "malformed message"),
    (batch(10_000_000, []), "got 10000000"),
    (batch(2, [0.1] * 119), "119 genes for 2 genomes"),
    (batch(2, [0.1] * 60 + [0.1, float("nan")] + [0.1] * 58), "genome 1: gene 1 is not a finite number"),
    (batch(1, [0.1] * 59 + [2.0]), "gene 59 must be in [-1, 1]"),
    (batch(1, [0.1] * 60, controller="quadruped"), "quadruped"),
    (batch(1, [0.1] * 60, steps=0), "steps must be in"),
    (batch(1, [0.1] * 60, model_json='{"frction_mu": 1}'), "unknown model setting \"frction_mu\""),
    (batch(1, [0.1] * 60, model_json='{"friction_mu": -3}'), "friction_mu"),
    (batch(1, [0.1] * 60, model_json='not json'), "not valid JSON"),
    (pb.Envelope(protocol_version=1).SerializeToString(), "wrong protocol version"),
]
for payload, expect in cases:
    why = refused(payload, expect)
hello = pb.Envelope(protocol_version=2)
hello.hello.worker_id, hello.hello.capacity = "intruder", 1
refused(hello.SerializeToString(), "unexpected hello")
# 65 batches in flight: the last is refused until replies come.
for k in range(64):
    raw.send(batch(1, near(WALKER, rng, 0.03), steps=2000, batch_id=100 + k))
why = refused(batch(1, [0.1] * 60, batch_id=999), "too many batches in flight")
# A message over the 32 MiB transport limit: ZeroMQ closes that connection; nothing else changes.
huge = ctx.socket(zmq.DEALER)
huge.linger = 0
huge.connect(client_endpoint)
huge.send(b"\x00" * (33 * 1024 * 1024))
huge.close()
with Client(client_endpoint, timeout=20) as c:
    assert c.evaluate_results(small, "global", 1200, **small_model) == done["small"]
raw.close()
ok(f"hostile client: garbage, a 10,000,000-genome batch, wrong lengths, NaN and out-of-range genes, an unknown "
   f"controller, steps 0, unknown, out-of-range and broken settings, protocol 1, a worker hello, 65 batches in "
   f"flight: each refused with its reason; a 33 MiB message dropped; the master still serves")

# 5. The client's own errors name the problem.
try:
    check_genomes([[0.0] * 60, [0.0] * 59])
    raise AssertionError("genomes of two lengths were accepted")
except ValueError as error:
    assert "genome 1 has 59 genes, genome 0 60" in str(error), error
try:
    with Client(client_endpoint, timeout=20) as c:
        c.evaluate([[0.0] * 59], "decoupled", 100)
    raise AssertionError("a 59-gene decoupled genome was accepted")
except BatchRefused as error:
    assert "60" in str(error) and "59" in str(error), error
try:
    with Client(client_endpoint, timeout=20) as c:
        c.evaluate([[0.0] * 60], "decoupled", 100, frction_mu=1)
    raise AssertionError("an unknown setting was accepted")
except BatchRefused as error:
    assert "frction_mu" in str(error), error
start = time.monotonic()
try:
    with Client("tcp://127.0.0.1:9", timeout=1) as c:
        c.evaluate([[0.0] * 60])
    raise AssertionError("an absent master answered")
except MasterUnreachable as error:
    assert "within 1 s" in str(error), error
assert time.monotonic() - start < 3
ok("client errors: ValueError for a 59-gene genome, BatchRefused naming an unknown setting, MasterUnreachable "
   "after the 1 s timeout")

# 6. The cache (the second master): a genome evaluated before under the same settings, or twice in
#    one batch, is evaluated once; the results are the same.
genomes = big[:40] + big[:10]
with Client(cached_endpoint, timeout=20) as c:
    first = c.evaluate_results(genomes, "decoupled", 1500)
    assert c.cache_hits == 0
    second = c.evaluate_results(genomes, "decoupled", 1500)
    assert c.cache_hits == 50, c.cache_hits
    other_steps = c.evaluate_results(genomes[:5], "decoupled", 1400)
    assert c.cache_hits == 50, "another horizon was answered from the cache"
assert first == second == done["big"][:40] + done["big"][:10]
ok("cache: 50 genomes (10 repeated within the batch) evaluated once, all 50 answered from the cache the second "
   "time with the same results; another horizon is not a hit")

# 7. Gait descriptors (docs/MODEL.md): asked for, each result carries the walk's, the same numbers
#    as --eval prints for it; the cache keeps them apart from results that did not ask.
from bipedevo.studies import gait  # noqa: E402

assert gait.DESCRIPTORS == bipedevo.client.DESCRIPTORS
pair = [WALKER, big[0]]
with Client(cached_endpoint, timeout=20) as c:
    plain = c.evaluate_results(pair, "decoupled", 1500)
    hits = c.cache_hits
    described = c.evaluate_results(pair, "decoupled", 1500, descriptors=True)
    assert c.cache_hits == hits, "a result without descriptors answered a batch that asks for them"
    again = c.evaluate_results(pair, "decoupled", 1500, descriptors=True)
    assert c.cache_hits == hits + 2, c.cache_hits
assert all(r.descriptors is None for r in plain)
assert described == again
for genes, r, p in zip(pair, described, plain):
    assert (r.fitness, r.steps, r.stop) == (p.fitness, p.steps, p.stop)
    ref = eval_file(genes, "decoupled", 1500, {})
    assert r.descriptors == ref["descriptors"], (r.descriptors, ref["descriptors"])
assert described[0].descriptors["phase_lag"] is not None
ok(f"descriptors: the walker's {described[0].descriptors} equal --eval's, bit for bit, as do a mutant's; "
   "fitness unchanged; cached apart from results without them")

# 8. MAP-Elites from Python (bipedevo.examples.map_elites) builds, through the service, the same
#    archive as bipedevo-master --algorithm map-elites for the same seed and settings.
from bipedevo.examples import map_elites  # noqa: E402

master_binary = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(worker_binary))), "master",
                             "bipedevo-master")
run = os.path.join(tmp, "map-elites")
subprocess.run([master_binary, "--algorithm", "map-elites", "--map-descriptors", "duty_factor,knee_angle",
                "--map-ranges", "0:1,-1.6:0", "--map-cells", "8", "--map-initial-batch", "60", "--map-batch-size", "30",
                "--map-batches", "6", "--steps", "600", "--seed", "4", "--local-threads", "1", "--status-bind", "",
                "--out", run, "--log-level", "warn"], check=True)
with open(os.path.join(run, "archive.json")) as f:
    master_archive = json.load(f)
with Client(cached_endpoint, timeout=20) as c:
    ours = map_elites.map_elites(c, 4, ["duty_factor", "knee_angle"], [(0.0, 1.0), (-1.6, 0.0)], 8, 60, 30, 6, steps=600)
assert len(ours) > 5, ours
assert map_elites.differences(ours, master_archive) == [], map_elites.differences(ours, master_archive)
with Client(cached_endpoint, timeout=20) as c:
    other = map_elites.map_elites(c, 5, ["duty_factor", "knee_angle"], [(0.0, 1.0), (-1.6, 0.0)], 8, 60, 30, 6, steps=600)
assert map_elites.differences(other, master_archive), "another seed gave the same archive"
ok(f"MAP-Elites in Python through the service: the master's archive ({len(ours)} elites of 64 cells) cell for "
   "cell and gene for gene; another seed differs")

# 9. A body from a URDF file: the committed quadruped bests (data/studies/quadruped/), sent with the
#    body's text, score their recorded fitness bit for bit; a biped genome on the quadruped and a
#    body file that is not there are refused, named.
QUADRUPED = os.path.join(TOP, "docs", "bodies", "quadruped.urdf")
for name in ("decoupled-seed5", "global-seed1"):
    with open(os.path.join(TOP, "data", "studies", "quadruped", name, "best.json")) as f:
        best = json.load(f)
    with Client(cached_endpoint, timeout=20) as c:
        [r] = c.evaluate_results([best["genes"]], best["controller"], best["evaluation_steps"], body=QUADRUPED,
                                 **best["settings"])
    assert r.fitness == best["fitness"], (name, r, best["fitness"])
with Client(cached_endpoint, timeout=20) as c:
    try:
        c.evaluate([WALKER], "decoupled", 200, body=QUADRUPED)
        raise AssertionError("a biped genome was scored on the quadruped")
    except BatchRefused as error:
        assert "60 genes for 1 genomes" in str(error) and "117" in str(error), error
    try:
        c.evaluate([WALKER], "decoupled", 200, body=os.path.join(tmp, "no-such-body.urdf"))
        raise AssertionError("a missing body file was sent")
    except ValueError as error:
        assert "no-such-body.urdf" in str(error), error
ok("a body from a URDF file: the quadruped's decoupled and global bests score their recorded fitness bit for bit; "
   "a biped genome on it and a missing body file are refused, named")
