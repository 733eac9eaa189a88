"""python3 tools/same_run.py OLD NEW [--added KEY,KEY...]: whether two run folders hold the same run.

Every file of OLD must be in NEW with the same bytes, or, for JSON files, the same content once
wall-clock timing ("timing", timing.csv), seals ("digest", "checksum") and the model settings
named by --added (new settings at their defaults, which a newer build writes into every
settings object) are set aside. JSON text inside a string (a checkpoint's sealed "body") is
compared as JSON. Prints each file that differs; exits 1 if any does.
"""
import argparse
import json
import os
import sys

SET_ASIDE = ("timing", "digest", "checksum")


def strip(value, added):
    if isinstance(value, str) and value.startswith("{"):
        return strip(json.loads(value), added)
    if isinstance(value, dict):
        return {k: strip(v, added) for k, v in value.items() if k not in added and k not in SET_ASIDE}
    if isinstance(value, list):
        return [strip(v, added) for v in value]
    return value


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--added", default="", help="model settings the newer build adds, comma-separated")
    args = parser.parse_args()
    added = set(filter(None, args.added.split(",")))
    differ = 0
    for root, _, files in os.walk(args.old):
        for name in sorted(files):
            old = os.path.join(root, name)
            new = os.path.join(args.new, os.path.relpath(old, args.old))
            if name == "timing.csv":
                continue
            if not os.path.exists(new):
                print(f"missing in {args.new}: {os.path.relpath(old, args.old)}")
                differ += 1
                continue
            a, b = open(old, "rb").read(), open(new, "rb").read()
            if a == b or (name.endswith(".json") and strip(json.loads(a), added) == strip(json.loads(b), added)):
                continue
            print(f"differ: {os.path.relpath(old, args.old)}")
            differ += 1
    print(f"{args.old} and {args.new}: {differ} files differ")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
