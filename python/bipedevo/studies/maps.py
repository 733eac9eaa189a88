#!/usr/bin/python3
"""The maps of gaits: MAP-Elites (bipedevo-master --algorithm map-elites) for each controller at one
evaluation budget, and what the maps show (docs/studies/maps.md).

    bipedevo maps run [--grid knee|frequency] [--controllers decoupled,global,contralateral,monolithic]
        [--seeds 1-3] [--evaluations 50000] [--runs runs/maps] [--docs data/studies/maps] [--threads N]
    bipedevo maps report [--docs data/studies/maps] [--figure maps.png]
    bipedevo maps judge [--docs data/studies/maps] [--steps 5000] [--lasting]

run: each controller's seeds one after another (a run that was stopped resumes from its
checkpoint; a seed whose archive is under --docs is not run again), the settings below fixed,
each finished run's archive.json, qd.csv, config.json and best.json copied to
DOCS/<controller>-seed<N>/. report: per run, its coverage, QD-score, best and its straight-legged
walks (STRAIGHT below); per controller, the cells only it reached. judge: each straight-legged
walk re-run in the paper's 5000-step test and judged by gait criteria v1 and v2.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

from .. import controllers, paths
from . import archive
from . import gait
from . import rerun
from .study_files import parse_seeds

TOP = paths.top()
# The maps study's controllers (docs/studies/preregistration-maps.md); any registered kind may be named.
CONTROLLERS = ("decoupled", "global", "contralateral", "monolithic")
# The grids, over the paper's 2000-step evaluation: hip phase lag (hops, walks, gallops) by mean knee
# angle (straight to crouched), and by step frequency (both feet's steps per second: a still stance,
# slow strides, quick shuffles; 0.4 Hz a cell, faster clipped into the last).
BATCHING = ["--map-cells", "20", "--map-initial-batch", "1000", "--map-batch-size", "200", "--steps", "2000"]
GRIDS = {
    "knee": ["--map-descriptors", "phase_lag,knee_angle", "--map-ranges", "0:360,-1.5707963267948966:0", *BATCHING],
    "frequency": ["--map-descriptors", "phase_lag,step_frequency", "--map-ranges", "0:360,0:8", *BATCHING],
}
INITIAL, BATCH = 1000, 200
# A straight-legged walk: the walk completed its 2000 steps, the hips swing in anti-phase (criterion
# v2's window, 135-225 degrees) and the mean knee angle is within 0.2 rad (11 degrees) of straight.
STRAIGHT = {"anti_phase_deg": (135.0, 225.0), "min_knee_rad": -0.2}
KEPT = ("archive.json", "qd.csv", "config.json", "best.json")


def run(args):
    args.master = args.master or paths.program("bipedevo-master")
    if not os.access(args.master, os.X_OK):
        sys.exit(f"bipedevo maps: no master at {args.master} (build first, or give --master)")
    if args.evaluations < INITIAL + BATCH or (args.evaluations - INITIAL) % BATCH:
        sys.exit(f"bipedevo maps: --evaluations must be {INITIAL} + a multiple of {BATCH}, got {args.evaluations}")
    batches = (args.evaluations - INITIAL) // BATCH
    for controller in args.controllers.split(","):
        if controller not in controllers.names():
            sys.exit(f"bipedevo maps: no controller {controller!r} (registered: {', '.join(controllers.names())})")
        for seed in parse_seeds(args.seeds):
            name = f"{controller}-seed{seed}"
            out, keep = os.path.join(args.runs, name), os.path.join(args.docs, name)
            if os.path.exists(os.path.join(keep, "archive.json")):
                print(f"[maps] {name}: committed earlier ({keep})", flush=True)
                continue
            if os.path.exists(os.path.join(out, "checkpoint.json")):
                command = [args.master, "--resume", out, "--map-batches", str(batches)]
            else:
                command = [args.master, "--algorithm", "map-elites", "--controller", controller, "--seed", str(seed),
                           *GRIDS[args.grid], "--map-batches", str(batches), "--out", out]
            command += ["--local-threads", str(args.threads), "--status-bind", "", "--log-level", "warn"]
            print(f"[maps] {name}: {' '.join(command[1:])}", flush=True)
            subprocess.run(command, check=True)
            os.makedirs(keep, exist_ok=True)
            for f in KEPT:
                shutil.copyfile(os.path.join(out, f), os.path.join(keep, f))


def straight_walks(a):
    low, high = STRAIGHT["anti_phase_deg"]
    return [e for e in a["elites"] if e["stop"] == "completed" and e["descriptors"]["phase_lag"] is not None
            and low <= e["descriptors"]["phase_lag"] <= high and e["descriptors"]["knee_angle"] >= STRAIGHT["min_knee_rad"]]


def report(args):
    runs = sorted(d for d in os.listdir(args.docs) if os.path.exists(os.path.join(args.docs, d, "archive.json")))
    if not runs:
        sys.exit(f"bipedevo maps: no archives under {args.docs}")
    archives = {d: archive.load(os.path.join(args.docs, d)) for d in runs}
    lines = ["| run | evaluations | elites | coverage | QD-score | best (ul) | straight-legged walks (best, ul) |",
             "|---|---|---|---|---|---|---|"]
    cells = {}
    for d, a in archives.items():
        s = archive.summary(a)
        with open(os.path.join(args.docs, d, "qd.csv")) as f:
            evaluations = f.read().strip().splitlines()[-1].split(",")[1]
        walks = straight_walks(a)
        best_walk = max((e["fitness"] for e in walks), default=None)
        lines.append(f"| {d} | {evaluations} | {s['elites']} | {100 * s['coverage']:.1f}% | {s['qd_score']:.1f} | "
                     f"{s['best']['fitness']:.2f} | {len(walks)}" + ("" if best_walk is None else f" ({best_walk:.2f})") + " |")
        cells.setdefault(d.rsplit("-seed", 1)[0], set()).update(e["cell"] for e in a["elites"])
    lines += ["", "| controller | cells reached (all seeds) | coverage by seed | reached by no other controller | "
              "reached by another, missed by it (their best there, ul) |", "|---|---|---|---|---|"]
    for c, reached in cells.items():
        others = set().union(*(v for k, v in cells.items() if k != c))
        missed = others - reached
        best_missed = max((e["fitness"] for k, a in archives.items() if k.rsplit("-seed", 1)[0] != c
                           for e in a["elites"] if e["cell"] in missed), default=None)
        coverages = [archive.summary(a)["coverage"] for k, a in archives.items() if k.rsplit("-seed", 1)[0] == c]
        lines.append(f"| {c} | {len(reached)} | {100 * min(coverages):.1f}-{100 * max(coverages):.1f}% | "
                     f"{len(reached - others)} | {len(missed)}"
                     + ("" if best_missed is None else f" ({best_missed:.2f})") + " |")
    print("\n".join(lines))
    if args.figure:
        archive.figure(list(archives.values()), args.figure, columns=len(archives) // len(cells))


LASTING_STEPS, LASTING_LEVEL = 20000, 20.0  # the held-out headline bar (docs/studies/preregistration-heldout.md)


def paper_test_of_elite(config, elite, genome, steps, trace):
    """An elite of a map whose config.json is CONFIG, written as a genome file GENOME and re-run
    noiselessly for STEPS steps: the worker's result and the trace's gait analysis."""
    with open(genome, "w") as f:
        json.dump({"controller": config["controller"], "genes": elite["genes"], "settings": config["model"]}, f)
    r = rerun.paper_test(genome, steps, trace)
    return r, gait.analyse(gait.load(trace), steps)


def v2_walks(docs, steps, scratch):
    """The straight-legged walks of the maps under DOCS that pass criterion v2 in the STEPS-step
    test: (run, elite, its genome file in SCRATCH) for each."""
    found = []
    for d in sorted(d for d in os.listdir(docs) if os.path.exists(os.path.join(docs, d, "archive.json"))):
        with open(os.path.join(docs, d, "config.json")) as f:
            config = json.load(f)
        for e in sorted(straight_walks(archive.load(os.path.join(docs, d))), key=lambda e: e["cell"]):
            genome = os.path.join(scratch, f"{os.path.basename(docs)}-{d}-{e['cell']}.json")
            _, g = paper_test_of_elite(config, e, genome, steps, os.path.join(scratch, "trace.csv"))
            if g["walks_v2"]:
                found.append((d, e, genome))
    return found


def judge(args):
    """Every straight-legged walk of the committed maps in the paper's 5000-step test, judged by
    criteria v1 and v2 from its trace (python/bipedevo/studies/gait.py): a map's walk is a 2000-step walk. With
    --lasting, each that passes v2 is also judged by the held-out headline bar: v2 over a 20000-step
    walk and a robustness curve 90% level of at least 20 (docs/studies/preregistration-maps.md)."""
    import robustness_curve
    runs = sorted(d for d in os.listdir(args.docs) if os.path.exists(os.path.join(args.docs, d, "archive.json")))
    lines = [f"| run | cell | lag (deg) | knee (rad) | 2000 steps (ul) | {args.steps} steps (ul, stop) | v1 | v2 (tests failed) |"
             + (" 20000 steps v2 | curve 90% level |" if args.lasting else ""),
             "|---|---|---|---|---|---|---|---|" + ("---|---|" if args.lasting else "")]
    counts = {"elites": 0, "walks": 0, "completed": 0, "v1": 0, "v2": 0, "lasting": 0}
    maps_counted = {}
    with tempfile.TemporaryDirectory() as scratch:
        for d in runs:
            a = archive.load(os.path.join(args.docs, d))
            counts["elites"] += len(a["elites"])
            maps_counted.setdefault(d.rsplit("-seed", 1)[0], set())
            with open(os.path.join(args.docs, d, "config.json")) as f:
                config = json.load(f)
            for e in sorted(straight_walks(a), key=lambda e: e["cell"]):
                genome, trace = os.path.join(scratch, "genome.json"), os.path.join(scratch, "trace.csv")
                r, g = paper_test_of_elite(config, e, genome, args.steps, trace)
                failed = g["v2"]["failed"]
                counts["walks"] += 1
                counts["completed"] += r["stop"] == "completed"
                counts["v1"] += bool(g["walks_stably"])
                counts["v2"] += not failed
                line = (f"| {d} | {e['cell']} | {e['descriptors']['phase_lag']:.0f} | {e['descriptors']['knee_angle']:.3f} | "
                        f"{e['fitness']:.2f} | {r['fitness']:.2f} ({r['stop']}) | {'yes' if g['walks_stably'] else 'no'} | "
                        f"{'passes' if not failed else ', '.join(failed)} |")
                if args.lasting:
                    if failed:
                        line += " - | - |"
                    else:
                        r20 = rerun.paper_test(genome, LASTING_STEPS, trace)
                        long_failed = gait.analyse(gait.load(trace), LASTING_STEPS)["v2"]["failed"]
                        level = robustness_curve.curve(genome, threads=args.threads)["level_90"]
                        lasting = not long_failed and level >= LASTING_LEVEL
                        counts["lasting"] += lasting
                        if lasting:
                            maps_counted[d.rsplit("-seed", 1)[0]].add(d)
                        line += (f" {'passes' if not long_failed else ', '.join(long_failed)} ({r20['fitness']:.2f} ul) |"
                                 f" {level:g}{' **meets the bar**' if lasting else ''} |")
                lines.append(line)
    print("\n".join(lines))
    print(f"\n{counts['elites']} elites, {counts['walks']} straight-legged walks: {counts['completed']} complete "
          f"{args.steps} steps, {counts['v1']} walk by v1, {counts['v2']} by v2")
    if args.lasting:
        print(f"{counts['lasting']} meet the bar (v2 over {LASTING_STEPS} steps and curve >= {LASTING_LEVEL:g}); maps that "
              "count: " + ", ".join(f"{c} {len(m)} of {sum(1 for d in runs if d.rsplit('-seed', 1)[0] == c)}"
                                    for c, m in sorted(maps_counted.items())))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run")
    r.add_argument("--controllers", default=",".join(CONTROLLERS))
    r.add_argument("--seeds", default="1-3")
    # 50,000 (250 evaluations per cell of the 20 x 20 grid), fixed before any run finished: 100,000 x 3
    # seeds x 4 controllers measured ~4 h of both cores here. A run is extended by resuming it with a
    # larger --evaluations (the same archive as a longer run from the start).
    r.add_argument("--evaluations", type=int, default=50_000)
    r.add_argument("--grid", choices=sorted(GRIDS), default="knee",
                   help="knee: phase_lag x knee_angle (runs/maps, data/studies/maps); frequency: phase_lag x "
                        "step_frequency (runs/maps-frequency, data/studies/maps-frequency)")
    r.add_argument("--runs")
    r.add_argument("--docs")
    r.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    r.add_argument("--master", default=None)
    p = sub.add_parser("report")
    p.add_argument("--docs", default=os.path.join(TOP, "data", "studies", "maps"),
                   help="the committed archives (data/studies/maps-frequency for the frequency grid)")
    p.add_argument("--figure")
    j = sub.add_parser("judge")
    j.add_argument("--docs", default=os.path.join(TOP, "data", "studies", "maps"))
    j.add_argument("--steps", type=int, default=5000)
    j.add_argument("--lasting", action="store_true",
                   help="also judge each v2 walk by v2 over 20000 steps and its robustness curve (>= 20)")
    j.add_argument("--threads", type=int, default=os.cpu_count() or 1, help="for the robustness curves")
    args = parser.parse_args()
    if args.command == "run":
        folder = "maps" if args.grid == "knee" else f"maps-{args.grid}"
        args.runs = args.runs or os.path.join(TOP, "runs", folder)
        args.docs = args.docs or os.path.join(TOP, "data", "studies", folder)
        try:
            parse_seeds(args.seeds)
        except ValueError:
            parser.error(f"--seeds {args.seeds!r}: give e.g. 1-3 or 1,2")
        run(args)
    elif args.command == "judge":
        judge(args)
    else:
        report(args)

