"""A client of bipedevo's evaluation service (bipedevo-master --serve).

Any optimizer can score genomes on bipedevo's workers, on the paper's biped or on a body from a
URDF file:

    from bipedevo.client import Client
    with Client("tcp://127.0.0.1:5557") as client:
        fitnesses = client.evaluate(genomes, controller="decoupled", steps=2000)
        on_four_legs = client.evaluate(genomes_117, body="docs/bodies/quadruped.urdf")

A genome is a sequence of floats in [-1, 1], as many as its controller kind's layout gives
(`bipedevo-worker --controllers` lists the kinds and their lengths on the biped; on a body,
`bipedevo-worker --describe G.json --body B.urdf`); the master checks the length and names it. Model settings are
keyword arguments named as in the "model" section of config.json (e.g. friction_mu=0.5); the rest
keep their defaults. The fitness of a genome is exactly what `bipedevo-worker --eval` computes for
it, bit for bit.

Runs with Debian's python3-zmq and python3-protobuf. The wire module (bipedevo.v2) is generated
from proto/ when the package is installed.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import zmq

try:
    from .v2 import bipedevo_pb2 as pb
except ImportError as error:  # pragma: no cover - a setup problem, named
    raise ImportError(
        "bipedevo.client needs the wire module bipedevo/v2/bipedevo_pb2.py, which installing the package "
        "generates from proto/ with protoc (pip install ./python, or bash tools/build.sh in a checkout)") from error

PROTOCOL_VERSION = 2
# Genomes per message (the master takes up to 50,000; smaller chunks pipeline better).
CHUNK = 2048
# Batches the master lets one client have in flight.
MAX_IN_FLIGHT = 64


class BipedevoError(Exception):
    """Anything the service refused or could not do."""


class MasterUnreachable(BipedevoError):
    """No answer from the master within the timeout."""


class BatchRefused(BipedevoError):
    """The master refused a batch; the message says why (settings, genes, limits)."""


# The gait descriptors a result carries when asked for, in the order of the wire (docs/MODEL.md,
# "Gait descriptors").
DESCRIPTORS = ("phase_lag", "step_frequency", "stride_length", "duty_factor", "knee_angle", "waist_height", "veer")


@dataclass(frozen=True)
class Result:
    fitness: float  # sagittal distance walked, ul
    steps: int  # steps simulated before the evaluation ended
    stop: str  # completed, fell, twisted, running, unstable or hopeless (model setting evaluation_cutoff_*)
    # With descriptors=True: {name: value, or None where the walk defines none}; else None.
    descriptors: dict[str, float | None] | None = None


def _descriptors_of(reply: Any, k: int) -> dict[str, float | None]:
    """The K-th genome's gait descriptors in a ClientReply, by name (None where undefined)."""
    n = len(DESCRIPTORS)
    values = reply.descriptors[k * n:(k + 1) * n]
    if len(values) != n:
        raise BipedevoError(f"the master sent {len(reply.descriptors)} descriptors for {len(reply.fitness)} genomes "
                            f"(expected {n} each: is it older than them?)")
    return {name: None if math.isnan(v) else v for name, v in zip(DESCRIPTORS, values)}


def check_genomes(genomes: Iterable[Sequence[float]]) -> list[list[float]]:
    """The genomes as lists of floats, all of one length; ValueError naming the first bad one. The
    length their controller kind needs is checked by the master, which names it."""
    out = []
    for k, genome in enumerate(genomes):
        genes = [float(g) for g in genome]
        if out and len(genes) != len(out[0]):
            raise ValueError(f"genome {k} has {len(genes)} genes, genome 0 {len(out[0])}: a batch's genomes are of one kind")
        for i, g in enumerate(genes):
            if not math.isfinite(g):
                raise ValueError(f"genome {k}, gene {i} is not a finite number ({g})")
            if not -1.0 <= g <= 1.0:
                raise ValueError(f"genome {k}, gene {i} must be in [-1, 1], got {g}")
        out.append(genes)
    return out


def read_body(path: str) -> str:
    """The URDF text of the body file PATH, sent with the settings (the model's "body_urdf"); the
    master reads and checks it."""
    try:
        with open(path) as f:
            return f.read()
    except OSError as error:
        raise ValueError(f"body {path!r}: {error.strerror}") from None


def _read_key(path: str) -> bytes:
    with open(path, "rb") as f:
        return f.readline().strip()


class Client:
    """One connection to the service. Not thread-safe: one Client per thread."""

    def __init__(self, endpoint: str, timeout: float = 30.0, heartbeat: float = 1.0,
                 curve_server_key: str | None = None, curve_public_key: str | None = None,
                 curve_secret_key: str | None = None) -> None:
        """timeout: seconds without any word from the master before MasterUnreachable (the master
        answers heartbeats, so a long batch does not time out while the master is there).
        CURVE: the master's public key file and this client's key pair (bipedevo-keygen)."""
        self.endpoint = endpoint
        self.timeout = float(timeout)
        self.heartbeat = float(heartbeat)
        self._curve = (curve_server_key, curve_public_key, curve_secret_key)
        if any(self._curve) and not all(self._curve):
            raise ValueError("CURVE needs curve_server_key, curve_public_key and curve_secret_key")
        self._context = zmq.Context.instance()
        self._socket = None
        self._next_batch = 1
        self.evaluations = 0  # genomes scored through this client
        self.cache_hits = 0
        self._connect()

    def _connect(self) -> None:
        socket = self._context.socket(zmq.DEALER)
        socket.linger = 0
        if all(self._curve):
            server, public, secret = self._curve
            socket.curve_serverkey = _read_key(server)
            socket.curve_publickey = _read_key(public)
            socket.curve_secretkey = _read_key(secret)
        try:
            socket.connect(self.endpoint)
        except zmq.ZMQError as error:
            socket.close()
            raise BipedevoError(f"cannot connect to {self.endpoint!r}: {error}") from error
        self._socket = socket

    def close(self) -> None:
        if self._socket is not None:
            self._socket.close()
            self._socket = None

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _send(self, envelope: Any) -> None:
        envelope.protocol_version = PROTOCOL_VERSION
        self._socket.send(envelope.SerializeToString())

    def evaluate(self, genomes: Iterable[Sequence[float]], controller: str = "decoupled", steps: int = 2000,
                 body: str | None = None, **model: Any) -> list[float]:
        """The fitness of each genome, in order."""
        return [r.fitness for r in self.evaluate_results(genomes, controller, steps, body=body, **model)]

    def evaluate_results(self, genomes: Iterable[Sequence[float]], controller: str = "decoupled", steps: int = 2000,
                         descriptors: bool = False, body: str | None = None, **model: Any) -> list[Result]:
        """A Result (fitness, steps, stop; with DESCRIPTORS, the walk's gait descriptors) for each
        genome, in order. BODY: a URDF file's path (docs/MODEL.md, "Bodies beyond the biped"); None:
        the paper's biped."""
        genomes = check_genomes(genomes)
        if not genomes:
            return []
        if body is not None:
            model = {**model, "body_urdf": read_body(body)}
        if self._socket is None:
            self._connect()
        model_json = json.dumps(model) if model else ""
        chunks = [genomes[k:k + CHUNK] for k in range(0, len(genomes), CHUNK)]
        results: list[list[Result] | None] = [None] * len(chunks)
        waiting: dict[int, int] = {}  # batch id -> chunk index
        sent = 0
        try:
            while sent < len(chunks) or waiting:
                while sent < len(chunks) and len(waiting) < MAX_IN_FLIGHT:
                    batch_id = self._next_batch
                    self._next_batch += 1
                    envelope = pb.Envelope()
                    batch = envelope.client_batch
                    batch.batch_id = batch_id
                    batch.controller = controller
                    batch.steps = int(steps)
                    batch.model_json = model_json
                    batch.genome_count = len(chunks[sent])
                    batch.descriptors = bool(descriptors)
                    for genome in chunks[sent]:
                        batch.genes.extend(genome)
                    self._send(envelope)
                    waiting[batch_id] = sent
                    sent += 1
                reply = self._receive()
                if reply is None:
                    continue
                index = waiting.pop(reply.batch_id, None)
                if index is None:
                    continue  # a reply to a batch given up earlier
                if reply.error:
                    raise BatchRefused(reply.error)
                results[index] = [Result(f, s, stop, _descriptors_of(reply, k) if descriptors else None)
                                  for k, (f, s, stop) in enumerate(zip(reply.fitness, reply.steps, reply.stop))]
                self.cache_hits += reply.cache_hits
        except BaseException:
            # Whatever stopped us (a refusal, Ctrl-C): the master need not finish the rest.
            if waiting and self._socket is not None:
                cancel = pb.Envelope()
                cancel.client_cancel.batch_ids.extend(waiting)
                try:
                    self._send(cancel)
                except zmq.ZMQError:
                    pass
            raise
        out = [r for chunk in results for r in chunk]
        self.evaluations += len(out)
        return out

    def _receive(self) -> Any:
        """The next client reply, or None after a heartbeat; MasterUnreachable after the timeout."""
        deadline = time.monotonic() + self.timeout
        while True:
            now = time.monotonic()
            if now >= deadline:
                self.close()  # a fresh connection next time
                raise MasterUnreachable(f"no answer from the master at {self.endpoint} within {self.timeout:g} s")
            if self._socket.poll(int(1000 * min(self.heartbeat, deadline - now))):
                envelope = pb.Envelope.FromString(self._socket.recv())
                kind = envelope.WhichOneof("body")
                if kind == "client_reply":
                    return envelope.client_reply
                if kind == "reject":
                    raise BipedevoError(f"the master refused a message: {envelope.reject.reason}")
                deadline = time.monotonic() + self.timeout  # a heartbeat: the master is there
                continue
            beat = pb.Envelope()
            beat.heartbeat.worker_id = "client"
            self._send(beat)

    def ask_tell(self, ask: Callable[[], list[Sequence[float]]], tell: Callable[[list, list[float]], None],
                 evaluations: int, controller: str = "decoupled", steps: int = 2000,
                 **model: Any) -> list[tuple[int, float]]:
        """Runs an ask/tell optimizer until `evaluations` genomes were scored.

        ask() returns a list of genomes; tell(genomes, fitnesses) takes their fitnesses. Returns
        the history: (evaluations so far, best fitness so far) after each generation."""
        history, used, best = [], 0, -math.inf
        while used < evaluations:
            genomes = ask()
            fitnesses = self.evaluate(genomes, controller, steps, **model)
            tell(genomes, fitnesses)
            used += len(genomes)
            best = max(best, max(fitnesses))
            history.append((used, best))
        return history
