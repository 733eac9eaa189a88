#!/usr/bin/python3
"""Clearance measured by stepping over things (docs/MODEL.md, "Bars across the path").

    bipedevo bars [--out docs/studies/bars.md] [--data data/studies/bars/bars.json] [GENOME ...]

Walks each walker's noiseless 5000-step test on the flat and over bars of 0.25, 0.5, 1, 2 and 4%
of a leg, and reports the highest height it clears beside its criterion v2 clearance. Without
GENOME arguments the walkers are the committed headline walkers (both headline pipelines, seeds
1-6 and held-out 101-106) and every straight-legged map walk that passes v2 in the 5000-step test
(the knee and frequency maps and the held-out maps).
"""
import argparse
import json
import os
import sys
import tempfile

from .. import paths
from . import gait
from . import maps
from . import rerun

TOP = rerun.TOP
STEPS = 5000
HEIGHTS_L = (0.0025, 0.005, 0.01, 0.02, 0.04)
# The bars' layout, given to the worker (docs/MODEL.md's values); a walker clears a height when both
# feet end beyond this many bars' far faces, the walk complete.
BARS_TO_PASS = 5
BAR_SPACING_UL, BAR_DEPTH_UL = 1.0, 0.05
# Four layouts a quarter of the spacing apart, so the bars meet the stride at four phases; a height
# is cleared when at least LAYOUTS_TO_CLEAR of them are.
BAR_FIRSTS_UL = (0.6, 0.85, 1.1, 1.35)
LAYOUTS_TO_CLEAR = 3
HEADLINE = {
    "decoupled headline (D)": "steps5000-push40worst2resampled-decoupled",
    "global headline (G)": "then60-clean1push40worst3resampled-frombest-body-mirrored-global-champion",
}
HEADLINE_FOLDERS = (("data/reproduction", range(1, 7)), ("data/studies/heldout", range(101, 107)))
MAP_FOLDERS = ("data/studies/maps", "data/studies/maps-frequency", "data/studies/maps-heldout")


def walkers(scratch):
    """(group, name, genome file) of every walker the test judges by default."""
    found = []
    for group, study in HEADLINE.items():
        for folder, seeds in HEADLINE_FOLDERS:
            for seed in seeds:
                genome = os.path.join(TOP, folder, f"{study}-seed{seed}", "best.json")
                if os.path.exists(genome):
                    found.append((group, f"{study}-seed{seed}", genome))
    for folder in MAP_FOLDERS:
        for run, elite, genome in maps.v2_walks(os.path.join(TOP, folder), STEPS, scratch):
            found.append(("map v2 walker", f"{os.path.basename(folder)}/{run} cell {elite['cell']}", genome))
    return found


def bars_passed(columns, first_ul):
    """Bars whose far face both feet are beyond at the walk's end."""
    rear = min(columns["left_foot_x"][-1], columns["right_foot_x"][-1])
    return int((rear - first_ul - BAR_DEPTH_UL) // BAR_SPACING_UL) + 1 if rear > first_ul + BAR_DEPTH_UL else 0


def walk(genome, trace, height_ul, first_ul=BAR_FIRSTS_UL[0]):
    """The paper's test over bars HEIGHT_UL high (0: the flat) whose first is FIRST_UL ahead: result, trace."""
    bars = ["--terrain", "bars", "--bar-height-ul", repr(height_ul), "--bar-first-ul", repr(first_ul),
            "--bar-spacing-ul", repr(BAR_SPACING_UL), "--bar-depth-ul", repr(BAR_DEPTH_UL)]
    result = rerun.paper_test(genome, STEPS, trace, bars if height_ul > 0 else [])
    return result, gait.load(trace)


def measure(genome, scratch):
    trace = os.path.join(scratch, "bars.csv")
    flat, columns = walk(genome, trace, 0.0)
    analysis = gait.analyse(columns, STEPS)
    leg = columns["waist_height"][0]
    row = {"flat_distance_ul": flat["fitness"], "flat_stop": flat["stop"], "v2": analysis["walks_v2"],
           "v2_failed": analysis["v2"]["failed"], "v2_clearance_L": analysis["v2"]["values"]["clearance_L"],
           "leg_ul": leg, "bars": [], "clears_L": 0.0}
    cleared_all = True
    for share in HEIGHTS_L:
        layouts = []
        for first in BAR_FIRSTS_UL:
            result, barred = walk(genome, trace, share * leg, first)
            passed = bars_passed(barred, first)
            layouts.append({"first_ul": first, "stop": result["stop"], "steps": result["steps"],
                            "distance_ul": result["fitness"], "bars_passed": passed,
                            "clears": result["stop"] == "completed" and passed >= BARS_TO_PASS})
        cleared = sum(1 for layout in layouts if layout["clears"])
        clears = cleared >= LAYOUTS_TO_CLEAR
        row["bars"].append({"height_L": share, "height_ul": share * leg, "layouts": layouts, "layouts_cleared": cleared,
                            "clears": clears})
        cleared_all = cleared_all and clears
        if cleared_all:
            row["clears_L"] = share
    return row


def percent(share):
    return f"{100 * share:g}%"


# What the counts mean, read from one traced walk (the command is in the text).
READING = """A foot is a cylinder 0.8 ul long and a bar 0.05 ul deep, so a foot often lands astride a bar and
stands on it: the test is walking over bars, stepping onto them included, not only lifting a foot
past them. Traced (`bipedevo-worker --eval data/reproduction/steps5000-push40worst2resampled-decoupled-seed1/best.json
--steps 5000 --terrain bars --bar-height-ul 0.036 --trace t.csv` and the paper test's noise flags off), the decoupled
headline walker of seed 1 at 1% of L steps both feet onto and past the first bar (their lowest
points 0.03 ul up, on its top) and then pitches forward, the waist running ahead of the feet, and
its walk ends as running at step 707. So what v2 measures, the highest point of a swing over the
flat, does not say whether a walk survives the ground it steps on: on this body the gaits found
keep walking over bars of half a percent of L at most, half the smallest clearance v2's threshold
rests on (the human minimum toe clearance, 1-2% of a leg), whatever their peak clearance, and
v2's bar neither picks the walkers that do nor rejects those that do not."""


def summary(rows):
    """The counts the page's findings rest on, from the rows."""
    n = len(rows)
    per_height = [sum(1 for r in rows if r["bars"][i]["clears"]) for i in range(len(HEIGHTS_L))]
    lowest = [r for r in rows if r["bars"][0]["clears"]]
    others = [r for r in rows if not r["bars"][0]["clears"]]
    span = lambda group: ("-" if not group else  # noqa: E731
                          f"{percent(round(min(r['v2_clearance_L'] for r in group), 4))}-"
                          f"{percent(round(max(r['v2_clearance_L'] for r in group), 4))}")
    high = [r for r in rows if r["v2_clearance_L"] is not None and r["v2_clearance_L"] >= gait.MIN_CLEARANCE_L]
    low_clearing = [r for r in lowest if r["v2_clearance_L"] < gait.MIN_CLEARANCE_L]
    return (f"Of the {n} walkers, " + ", ".join(f"{c} clear {percent(h)}" for c, h in zip(per_height, HEIGHTS_L))
            + f" of L. The {len(lowest)} that clear {percent(HEIGHTS_L[0])} have a v2 clearance of {span(lowest)}; the "
            f"{len(others)} that do not, {span(others)}. v2's bar ({percent(gait.MIN_CLEARANCE_L)}) passes {len(high)} "
            f"walkers, of which {sum(1 for r in high if r['bars'][0]['clears'])} clear {percent(HEIGHTS_L[0])}, and "
            f"rejects {len(low_clearing)} that clear it.")


def table(rows):
    lines = ["# Clearance measured by stepping over bars", "",
             "<!-- generated by python/bipedevo/studies/bars.py; the test: docs/MODEL.md, \"Bars across the path\" -->", "",
             f"Each walker's noiseless {STEPS}-step walk over bars across its path (one every {BAR_SPACING_UL:g} ul, "
             f"{BAR_DEPTH_UL:g} ul deep) of " + ", ".join(percent(h) for h in HEIGHTS_L) + " of a leg L, in four layouts "
             "(the first bar " + ", ".join(f"{f:g}" for f in BAR_FIRSTS_UL) + " ul ahead of the start). A layout is "
             f"cleared when the walk completes and both feet end beyond its {BARS_TO_PASS}th bar, a height when "
             f"{LAYOUTS_TO_CLEAR} of the 4 layouts are (each cell: layouts cleared; bars passed in each). The walker's "
             "clearance by bars is the highest height cleared with every lower one. v2's clearance is the flat walk's median peak swing clearance of its worse foot "
             "(criterion v2 asks 2% of L).", "",
             "| walker | group | flat (ul, stop) | v2 | v2 clearance | " + " | ".join(percent(h) for h in HEIGHTS_L)
             + " | clears by bars |",
             "|---|---|---|---|---|" + "---|" * len(HEIGHTS_L) + "---|"]
    for r in rows:
        cells = [f"{'**clears**' if b['clears'] else 'no'} ({b['layouts_cleared']} of {len(BAR_FIRSTS_UL)}; bars "
                 + "/".join(str(layout["bars_passed"]) for layout in b["layouts"]) + ")" for b in r["bars"]]
        clearance = "-" if r["v2_clearance_L"] is None else percent(round(r["v2_clearance_L"], 4))
        lines.append(f"| {r['name']} | {r['group']} | {r['flat_distance_ul']:.2f} ({r['flat_stop']}) | "
                     f"{'passes' if r['v2'] else ', '.join(r['v2_failed'])} | {clearance} | " + " | ".join(cells)
                     + f" | {percent(r['clears_L']) if r['clears_L'] else 'none'} |")
    lines += ["", "## What it shows", "", summary(rows), "", READING, "", "How many walkers clear each height, by their v2 clearance:", "",
              "| v2 clearance | walkers | " + " | ".join(percent(h) for h in HEIGHTS_L) + " |",
              "|---|---|" + "---|" * len(HEIGHTS_L)]
    bands = ((0.0, 0.005), (0.005, 0.01), (0.01, 0.015), (0.015, 0.02), (0.02, 1.0))
    for low, high in bands:
        members = [r for r in rows if r["v2_clearance_L"] is not None and low <= r["v2_clearance_L"] < high]
        if not members:
            continue
        counts = [sum(1 for r in members if r["bars"][i]["clears"]) for i in range(len(HEIGHTS_L))]
        lines.append(f"| {percent(low)}-{percent(high) if high < 1 else 'up'} | {len(members)} | "
                     + " | ".join(f"{c} of {len(members)}" for c in counts) + " |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("genomes", nargs="*", help="genome files (default: the headline and map v2 walkers)")
    parser.add_argument("--out", default="", help="write the table here (default: stdout)")
    parser.add_argument("--data", default="", help="write every measurement here as JSON")
    args = parser.parse_args()
    paths.program("bipedevo-worker")
    with tempfile.TemporaryDirectory() as scratch:
        chosen = [("given", g, g) for g in args.genomes] if args.genomes else walkers(scratch)
        rows = []
        for group, name, genome in chosen:
            print(f"[bars] {name}", file=sys.stderr, flush=True)
            rows.append({"group": group, "name": name} | measure(genome, scratch))
    text = table(rows)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)
    if args.data:
        os.makedirs(os.path.dirname(os.path.abspath(args.data)), exist_ok=True)
        with open(args.data, "w") as f:
            json.dump(rows, f, indent=1)
            f.write("\n")
    return 0

