#!/usr/bin/python3
"""A run folder's fitness and stop reasons as a PNG (or several runs compared on one chart), for a
finished run or one still going: its stats.csv (GA) or qd.csv (MAP-Elites), nothing else.

    /usr/bin/python3 studies/plot.py RUN [RUN ...] [--out RUN/fitness.png]
"""
import argparse
import os
import sys

import figures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="run folders (bipedevo-master --out)")
    parser.add_argument("--out", help="the PNG (default: the first run's fitness.png)")
    args = parser.parse_args()
    try:
        path = figures.run_figure(args.runs, args.out or os.path.join(args.runs[0], "fitness.png"))
    except (OSError, ValueError, KeyError) as error:
        print(f"plot.py: {error}", file=sys.stderr)
        return 2
    print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
