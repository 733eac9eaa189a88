#!/usr/bin/python3
"""A run folder's fitness and stop reasons as a PNG (or several runs compared on one chart), for a
finished run or one still going: its stats.csv (GA) or qd.csv (MAP-Elites), nothing else.

    bipedevo plot RUN [RUN ...] [--out RUN/fitness.png]
"""
import argparse
import os
import sys

from . import figures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="run folders (bipedevo-master --out)")
    parser.add_argument("--out", help="the PNG (default: the first run's fitness.png)")
    args = parser.parse_args()
    try:
        path = figures.run_figure(args.runs, args.out or os.path.join(args.runs[0], "fitness.png"))
    except (OSError, ValueError, KeyError) as error:
        print(f"bipedevo plot: {error}", file=sys.stderr)
        return 2
    print(path)
    return 0

