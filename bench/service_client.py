"""The client side of bench/service.sh: evaluations per second through the evaluation service,
and the client's overhead per batch. Prints one "name value" line per figure.

    build/venv/bin/python bench/service_client.py ENDPOINT MODE
MODE: same CHECKPOINT BATCH  (the population of a GA checkpoint, in batches of BATCH genomes,
                              early stops off: every evaluation 2000 steps)
      roundtrip N         (N one-genome, one-step batches: the round trip)
      bulk GENOMES        (one batch, null-evaluation workers: the per-genome cost of the path)
"""
import json
import random
import statistics
import sys
import time

from bipedevo.client import Client

FULL_LENGTH = {"fall_height_fraction": 0, "twist_limit_rad": 3.14159, "airborne_steps_limit": 2000}
endpoint, mode = sys.argv[1], sys.argv[2]
rng = random.Random(1)


def genomes(n):
    return [[round(rng.uniform(-1, 1), 2) for _ in range(60)] for _ in range(n)]


with Client(endpoint, timeout=120) as client:
    if mode == "same":
        with open(sys.argv[3]) as f:
            population = [i["genes"] for i in json.loads(json.load(f)["body"])["population"]]
        size = int(sys.argv[4])
        start = time.perf_counter()
        for k in range(0, len(population), size):
            client.evaluate(population[k:k + size], "decoupled", 2000, **FULL_LENGTH)
        print("rate", len(population) / (time.perf_counter() - start))
    elif mode == "roundtrip":
        g = genomes(1)
        times = []
        for _ in range(int(sys.argv[3])):
            start = time.perf_counter()
            client.evaluate(g, "decoupled", 1)
            times.append(time.perf_counter() - start)
            g[0][0] = -g[0][0] if g[0][0] else 0.5  # not the same genome twice in a row
        print("roundtrip_ms", 1000 * statistics.median(times))
    elif mode == "bulk":
        batch = genomes(int(sys.argv[3]))
        start = time.perf_counter()
        client.evaluate(batch, "decoupled", 2000)
        print("per_genome_us", 1e6 * (time.perf_counter() - start) / len(batch))
