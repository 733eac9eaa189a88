#!/usr/bin/python3
"""Robustness over the gait cycle (docs/MODEL.md, "Robustness over the gait cycle"): a genome's
noiseless walk pushed at 8 phases of 3 strides, in 4 directions, at each magnitude of a ladder,
and its friction changed from the same moments; per magnitude the share of pushes withstood and
the 90% level (the largest magnitude that it and every smaller one are withstood at).

    bipedevo robustness-curve GENOME.json [--threads 2] [--json]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile

from .. import paths
from . import gait
from . import rerun

STEPS = 5000
FIRST_ROW = 2500     # the strides pushed begin at or after this row
STRIDES, PHASES = 3, 8
LEVEL = 0.9


def push_rows(columns, first=FIRST_ROW, strides=STRIDES, phases=PHASES):
    """The rows pushed: PHASES per stride of the first STRIDES left strides beginning at or after
    FIRST; [] when the walk has fewer such strides."""
    steps = gait.steps_of(gait.debounced_contact(columns, "left"), first)
    if len(steps) < strides + 1:
        return []
    return [s + round(k * (e - s) / phases) for s, e in zip(steps, steps[1:strides + 1]) for k in range(phases)]


def summarise(walks):
    """The share withstood per push magnitude (and per direction) and per friction factor, and the 90% level."""
    pushes, frictions = {}, {}
    for walk in walks:
        if walk["kind"] == "push":
            pushes.setdefault(walk["force"], {}).setdefault(walk["direction"], []).append(walk["withstood"])
        else:
            frictions.setdefault(walk["factor"], []).append(walk["withstood"])
    share = lambda flags: sum(flags) / len(flags) if flags else 0.0  # noqa: E731
    per_force = {f: share([w for d in by.values() for w in d]) for f, by in sorted(pushes.items())}
    level = 0.0
    for force, fraction in per_force.items():
        if fraction < LEVEL:
            break
        level = force
    return {
        "pushes": [{"force": f, "withstood": per_force[f],
                    "by_direction": {d: share(w) for d, w in by.items()}} for f, by in sorted(pushes.items())],
        "frictions": [{"factor": f, "withstood": share(w)} for f, w in sorted(frictions.items())],
        "level_90": level,
    }


def curve_of(genome, test, columns, threads=2):
    """The curve of GENOME (a genome file) from its noiseless STEPS-step walk already run (TEST, the
    worker's result, and COLUMNS, its trace): its push rows, every walk's share and the 90% level.
    A walk that did not complete, or has no three strides to push, withstands nothing."""
    completed = test["steps"] >= STEPS
    rows = push_rows(columns) if completed else []
    if not rows:
        return {"rows": [], "completed": completed, "level_90": 0.0, "pushes": [], "frictions": []}
    out = subprocess.run([paths.program("bipedevo-robustness"), "--eval", genome, "--steps", str(STEPS), "--curve-rows",
                          ",".join(map(str, rows)), "--threads", str(threads)],
                         check=True, capture_output=True, text=True).stdout
    return {"rows": rows, "completed": True, **summarise(json.loads(out)["walks"])}


def curve(genome: str, threads: int = 2) -> dict:
    """curve_of GENOME, running its noiseless STEPS-step walk first."""
    with tempfile.TemporaryDirectory() as scratch:
        trace = os.path.join(scratch, "trace.csv")
        test = rerun.paper_test(genome, STEPS, trace)
        columns = gait.load(trace)
    return curve_of(genome, test, columns, threads)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("genome")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    try:
        result = curve(args.genome, args.threads)
    except (OSError, ValueError, KeyError, subprocess.CalledProcessError) as error:
        print(f"bipedevo robustness-curve: {error}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result))
        return 0
    if not result["rows"]:
        print("no three strides after step 2500 to push (the walk did not complete or does not step)")
        return 0
    print(f"pushed at rows {result['rows'][0]}-{result['rows'][-1]} ({len(result['rows'])} moments x 4 directions)")
    for p in result["pushes"]:
        dirs = "  ".join(f"{d} {v:.2f}" for d, v in p["by_direction"].items())
        print(f"push {p['force']:6g}: {p['withstood']:.2f}   ({dirs})")
    for f in result["frictions"]:
        print(f"friction x {f['factor']:4g}: {f['withstood']:.2f}")
    print(f"90% level: {result['level_90']:g}")
    return 0

