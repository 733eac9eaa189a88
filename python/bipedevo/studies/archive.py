#!/usr/bin/python3
"""A MAP-Elites archive (bipedevo-master --algorithm map-elites) as a table, and as heat maps.

    bipedevo archive RUN [RUN ...] [--top N] [--figure maps.png]

For each run folder: its grid, coverage, QD-score and best, then its N fittest elites (cell,
coordinates, fitness, the grid's descriptors, the elite's genome file). --figure draws each run's
archive as a heat map of fitness per cell (for three descriptors, the fittest over the third),
side by side on one colour scale.
"""
import argparse
import json
import math
import os
import sys


def load(run):
    path = os.path.join(run, "archive.json")
    try:
        with open(path) as f:
            archive = json.load(f)
        shape = archive["shape"]
        return {"run": run, "cells": int(shape["cells"]), "descriptors": shape["descriptors"],
                "batch": archive["batch"], "elites": archive["elites"]}
    except (OSError, ValueError, KeyError, TypeError) as error:
        raise ValueError(f"{path}: not a MAP-Elites archive ({error})") from None


def summary(a):
    """Coverage, QD-score (the sum of the elites' fitness above 0) and the best elite of an archive."""
    size = a["cells"] ** len(a["descriptors"])
    best = max(a["elites"], key=lambda e: (e["fitness"], -e["cell"]), default=None)
    return {"elites": len(a["elites"]), "cells": size, "coverage": len(a["elites"]) / size,
            "qd_score": sum(max(0.0, e["fitness"]) for e in a["elites"]), "best": best}


def table(a, top):
    s = summary(a)
    grid = " x ".join(f"{d['name']} [{d['min']:g}, {d['max']:g})" for d in a["descriptors"])
    lines = [f"{a['run']}: {a['cells']} cells per descriptor over {grid}, after batch {a['batch']}",
             f"  {s['elites']} elites of {s['cells']} cells ({100 * s['coverage']:.1f}%), QD-score {s['qd_score']:.2f}"]
    names = [d["name"] for d in a["descriptors"]]
    lines.append("  | cell | coordinates | fitness | stop | " + " | ".join(names) + " | genome |")
    lines.append("  |---|---|---|---|" + "---|" * len(names) + "---|")
    for e in sorted(a["elites"], key=lambda e: (-e["fitness"], e["cell"]))[:top]:
        values = " | ".join("-" if e["descriptors"][n] is None else f"{e['descriptors'][n]:.3f}" for n in names)
        genome = os.path.join(a["run"], "elites", f"{e['cell']:06d}.json")
        lines.append(f"  | {e['cell']} | {tuple(e['coordinates'])} | {e['fitness']:.3f} | {e['stop']} | {values} | "
                     f"{genome if os.path.exists(genome) else '(at the end of the run)'} |")
    return "\n".join(lines)


def grid_of(a):
    """Fitness per cell over the first two descriptors (the fittest over a third), NaN where empty."""
    cells = a["cells"]
    dims = len(a["descriptors"])
    rows = cells if dims >= 2 else 1
    grid = [[math.nan] * cells for _ in range(rows)]
    for e in a["elites"]:
        c = e["coordinates"]
        x, y = c[0], (c[1] if dims >= 2 else 0)
        if math.isnan(grid[y][x]) or e["fitness"] > grid[y][x]:
            grid[y][x] = e["fitness"]
    return grid


def figure(archives, path, columns=None):
    """The archives' heat maps side by side, COLUMNS to a row (default: all in one row)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    grids = [np.array(grid_of(a)) for a in archives]
    values = np.concatenate([g[~np.isnan(g)] for g in grids]) if grids else np.array([])
    top = float(values.max()) if values.size else 1.0
    columns = columns or max(len(archives), 1)
    rows = -(-len(archives) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3.6 * columns + 1.2, 3.4 * rows + 0.4), squeeze=False,
                             constrained_layout=True)
    for ax in axes.flat[len(archives):]:
        ax.set_visible(False)
    for ax, a, g in zip(axes.flat, archives, grids):
        d = a["descriptors"]
        extent = [d[0]["min"], d[0]["max"], d[1]["min"] if len(d) > 1 else 0, d[1]["max"] if len(d) > 1 else 1]
        image = ax.imshow(g, origin="lower", extent=extent, aspect="auto", cmap="viridis", vmin=0, vmax=top)
        ax.set_xlabel(d[0]["name"])
        ax.set_ylabel(d[1]["name"] if len(d) > 1 else "")
        s = summary(a)
        ax.set_title(f"{os.path.basename(os.path.normpath(a['run']))}\n{s['elites']} elites, "
                     f"QD {s['qd_score']:.0f}", fontsize=9)
    fig.colorbar(image, ax=axes.ravel().tolist(), label="fitness (ul)", shrink=0.9)
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="run folders holding archive.json")
    parser.add_argument("--top", type=int, default=10, help="elites listed per archive (default 10)")
    parser.add_argument("--figure", help="draw the archives' heat maps to this PNG")
    args = parser.parse_args()
    if args.top < 0:
        parser.error(f"--top must be at least 0, got {args.top}")
    try:
        archives = [load(run) for run in args.runs]
    except ValueError as error:
        print(f"bipedevo archive: {error}", file=sys.stderr)
        return 2
    for a in archives:
        print(table(a, args.top))
    if args.figure:
        figure(archives, args.figure)
    return 0

