#!/usr/bin/python3
"""The studies, one command: list them, run one (resumable), report one or all.

    bipedevo study list
    bipedevo study run NAME [--seeds 1-6] [--runs lasting-runs] [--docs data/reproduction] [--threads N]
    bipedevo study report [NAME] [--docs data/reproduction] [--jobs N]

A study is a file, studies/files/NAME.toml (python/bipedevo/studies/study_files.py says what it holds); a new
study is a new file. `run` evolves its seeds one after another (interrupted, the same command
resumes; a seed already committed under DOCS is not run again) and copies each best to
DOCS/NAME-seedN/. `report NAME` measures that study's committed bests (and those of the study its
push bar comes from) and prints its table; `report` alone rewrites DOCS/lasting.md and the results
page (python/bipedevo/studies/results.py).
"""
import argparse
import os
import sys

from . import lasting
from . import results


def list_studies():
    print(f"{'study':72s} {'controller':10s} {'seeds':8s} judged  label")
    for s in lasting.STUDY_FILES:
        seeds = lasting.seeds_text(s.seeds) if s.seeds else "-"
        print(f"{s.name:72s} {s.controller:10s} {seeds:8s} {'yes' if s.lasting else 'no ':3s}     {s.label}")
    return 0


def report_one(name, docs, jobs):
    chosen = [study for study in lasting.STUDIES if study[1] == name]
    if not chosen:
        judged = ", ".join(s[1] for s in lasting.STUDIES)
        sys.exit(f"bipedevo study: {name!r} is not a study the report judges (`lasting = true`); those are: {judged}")
    controller = chosen[0][0]
    reference = lasting.reference_of(controller, name)
    with_reference = [s for s in lasting.STUDIES if s[1] == reference and s[1] != name] + chosen
    lasting.report(docs, jobs, "-", with_reference)
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    commands.add_parser("list", help="every study file, its controller, committed seeds and label")
    run = commands.add_parser("run", help="evolve a study's seeds (resumable) and commit their bests")
    run.add_argument("name")
    report = commands.add_parser("report", help="one study's table, or (without NAME) every report")
    report.add_argument("name", nargs="?")
    defaults = lasting.parser_of().parse_args([])
    for sub in (run, report):
        sub.add_argument("--docs", default=defaults.docs)
    run.add_argument("--seeds", default=defaults.seeds)
    run.add_argument("--runs", default=defaults.runs)
    run.add_argument("--threads", type=int, default=defaults.threads)
    run.add_argument("--master", default=defaults.master)
    report.add_argument("--jobs", type=int, default=defaults.jobs)
    args = parser.parse_args()
    if args.command == "list":
        return list_studies()
    if args.command == "run":
        if args.threads < 1:
            parser.error(f"--threads must be at least 1, got {args.threads}")
        lasting.run_study(argparse.Namespace(run=args.name, seeds=args.seeds, runs=args.runs, docs=args.docs,
                                             master=args.master, threads=args.threads, generations=None,
                                             status_bind=""))
        return 0
    if args.jobs < 1:
        parser.error(f"--jobs must be at least 1, got {args.jobs}")
    if args.name:
        return report_one(args.name, args.docs, args.jobs)
    lasting.report(args.docs, args.jobs, os.path.join(lasting.rerun.pages_of(args.docs), "lasting.md"))
    return results.main_write()

