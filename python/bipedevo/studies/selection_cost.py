#!/usr/bin/python3
"""Where a run's simulation time goes: the share of simulated steps spent on genomes that did not
survive their generation, from a run folder's fitness-cache.bin (every evaluation, in generation
order, with its steps) and stats.csv.

A genome survives the paper's truncation (the best half of the population) only with a fitness
at least the generation's median (the mean of its 100th and 101st best), so "below the median"
is "did not survive", but for ties at the median. Noiseless runs only: under evaluation noise the
file holds the steps of the trial that went least far, not the steps simulated.

    bipedevo selection-cost RUN_FOLDER...
"""
import csv
import json
import struct
import sys

MAGIC = b"bipedevo-fitness-cache-1\n"  # master/fitness_cache.cpp


def selection_cost(run):
    with open(f"{run}/best.json") as f:
        genes = len(json.load(f)["genes"])
    with open(f"{run}/fitness-cache.bin", "rb") as f:
        data = f.read()
    if not data.startswith(MAGIC):
        raise ValueError(f"{run}/fitness-cache.bin is not a bipedevo fitness cache")
    data = data[len(MAGIC):]
    size = genes + 8 + 4 + 1
    entries = [struct.unpack_from("<di", data, i + genes) for i in range(0, len(data) - size + 1, size)]
    with open(f"{run}/stats.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    k = total = lost = late_total = late_lost = 0
    for row in rows:
        chunk = entries[k:k + int(row["evaluations"])]  # cache hits are not evaluations
        k += len(chunk)
        for fitness, steps in chunk:
            below = fitness < float(row["median"])
            total += steps
            lost += steps if below else 0
            if int(row["generation"]) >= 100:
                late_total += steps
                late_lost += steps if below else 0
    return k, total, lost / total, late_lost / late_total if late_total else float("nan")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| run | evaluations | steps simulated | on genomes that did not survive | the same from generation 100 |")
    print("|---|---|---|---|---|")
    for run in sys.argv[1:]:
        n, total, share, late = selection_cost(run.rstrip("/"))
        print(f"| {run.rstrip('/').split('/')[-1]} | {n} | {total:,} | {share:.0%} | {late:.0%} |")

