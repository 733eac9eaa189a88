#!/usr/bin/python3
"""Lasting walkers: the committed bests of the paper's protocol, the 5000-step departures and the
studies beyond them, side by side at 5000 and at 20000 steps, under pushes and other frictions.

Each best under data/reproduction/<study>-seed<N>/ is re-run with the settings it records
(evaluation noise off): 5000 steps and 20000 steps, each trace judged by python/bipedevo/studies/gait.py's
criterion, and under bipedevo-robustness (5000 steps, a push halfway, frictions 0.5-1.5, counted
when the biped lasts 90% of its steps and covers half its distance). Writes
docs/reproduction/lasting.md (included in docs/REPRODUCTION.md by python/bipedevo/studies/experiment.py) and two
figures in docs/reproduction/figures/.

    bipedevo lasting [--docs data/reproduction] [--jobs 2]

With --run STUDY it evolves that study's runs instead (one after another, each on every core;
interrupted, the same command resumes it) and copies their bests to data/reproduction/:

    bipedevo lasting --run steps5000-push40x2-decoupled [--seeds 1-6] [--runs lasting-runs]
"""
import argparse
import concurrent.futures
import csv
import glob
import json
import os
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import textwrap
import time

from .. import paths
from . import champion
from . import gait
from . import figures
from . import rerun
from . import robustness_curve
from . import study_files
from .study_files import parse_seeds

TOP = paths.top()
# The paper's test (5000 steps), also the walk the robustness curve pushes; and the longer test.
TEST_STEPS, LONG_STEPS = robustness_curve.STEPS, 20000

# The studies, from their files (studies/files/NAME.toml, python/bipedevo/studies/study_files.py): every study can
# be run; those with `lasting = true` are judged by the report, in their `order`.
STUDY_FILES = study_files.load_all()
BY_NAME = {s.name: s for s in STUDY_FILES}
CHAMPION_LABEL = "the same runs, each one's champion of its last bests on fresh pushed 20000-step walks"


def with_champions(studies):
    """(controller, name, label, flags) of each study, and after each championed one its champion study."""
    for s in studies:
        yield s.controller, s.name, s.label, s.flags
        if s.champion:
            yield s.controller, f"{s.name}-champion", CHAMPION_LABEL, s.flags


# (controller, study folder prefix, column label, the master's flags beyond --controller and
# --seed), in the report's column order.
STUDIES = list(with_champions(s for s in STUDY_FILES if s.lasting))
RUNNABLE = list(with_champions(STUDY_FILES))
# Studies whose seed N starts from another study's seed N: its run's last population, whose run
# must have finished (CONTINUED), or its committed best (FROM_BEST, so that no run folder is needed).
CONTINUED = {s.name: s.start_study for s in STUDY_FILES if s.start_from == "last-population"}
FROM_BEST = {s.name: s.start_study for s in STUDY_FILES if s.start_from == "best"}
# Studies whose runs also give a champion study (STUDY-champion, listed after STUDY): the same runs,
# each one's best replaced by its champion (python/bipedevo/studies/champion.py: the last generations' bests
# re-ranked on pushed walks drawn afresh), with the runs' controller and flags.
CHAMPIONED = tuple(s.name for s in STUDY_FILES if s.champion)
# A champion study's folder prefix -> the study whose runs it ranks.
CHAMPION_OF = {f"{study}-champion": study for study in CHAMPIONED}
# The studies whose bests are also pushed over the whole gait cycle (python/bipedevo/studies/robustness_curve.py).
CURVED = tuple(n for s in STUDY_FILES for n, on in ((s.name, s.curve), (f"{s.name}-champion", s.champion_curve)) if on)
# The pre-registered bar (docs/studies/preregistration-heldout.md): criterion v2 over LONG_STEPS and
# the curve's 90% level at least this push.
CURVE_BAR = 20.0

# Each controller's noiseless 5000-step selection: the pushes it withstands are the yardstick of
# "push-robust" (4x its median, laterally and frontally); a study names the noiseless selection with
# its inputs as its `reference`.
REFERENCE = {"decoupled": "steps5000-decoupled", "global": "steps5000-gain0.1-mirrored-global"}
REFERENCE_OF_STUDY = {n: s.reference for s in STUDY_FILES if s.reference
                      for n in (s.name, f"{s.name}-champion")}
PUSH_FACTOR = 4


def reference_of(controller, study):
    return REFERENCE_OF_STUDY.get(study, REFERENCE[controller])


def how_evolved(flags, study=None):
    """The report's words for a study's flags."""
    if not flags:
        return "the paper's protocol"
    text = f"`{' '.join(flags)}`"
    if study in CONTINUED:
        return f"{text}, generation 0 the last population of {CONTINUED[study]}-seedN (`--initial-population`)"
    if study in FROM_BEST:
        return f"{text}, generation 0 the best of {FROM_BEST[study]}-seedN and random genomes (`--initial-population`)"
    return text if "--steps" in flags else f"the paper's protocol, {text}"


def seeds_text(seeds):
    """parse_seeds' inverse: [1, 2, 3, 5] -> "1-3,5"."""
    spans = []
    for seed in sorted(seeds):
        if spans and seed == spans[-1][1] + 1:
            spans[-1][1] = seed
        else:
            spans.append([seed, seed])
    return ",".join(str(first) if first == last else f"{first}-{last}" for first, last in spans)


def run_master(command):
    """Runs a master to its end; interrupted (Ctrl-C or SIGTERM), lets it stop at its generation's
    end (the checkpoint then holds every generation it finished) before passing the interrupt on."""
    process = subprocess.Popen(command)
    try:
        code = process.wait()
    except KeyboardInterrupt:
        process.send_signal(signal.SIGINT)
        process.wait()
        raise
    if code != 0:
        raise subprocess.CalledProcessError(code, command)


def initial_population(runs, docs, study, seed):
    """The master's flags seeding STUDY's seed SEED from its base run under RUNS or its base best
    under DOCS (none if it has none); exits naming the base run when it has not finished."""
    if study in FROM_BEST:
        best = os.path.join(docs, f"{FROM_BEST[study]}-seed{seed}", "best.json")
        if not os.path.exists(best):
            sys.exit(f"bipedevo lasting: {study}-seed{seed} starts from {best}, which does not exist")
        return ["--initial-population", best]
    if study not in CONTINUED:
        return []
    base = os.path.join(runs, f"{CONTINUED[study]}-seed{seed}")
    if not os.path.exists(os.path.join(base, "best.json")):
        sys.exit(f"bipedevo lasting: {study}-seed{seed} starts from {base}, which has not finished "
                 f"(run --run {CONTINUED[study]} --seeds {seed} first)")
    return ["--initial-population", base]


def generations_flags(flags, override=None):
    """The --generations flag of a study's FLAGS (OVERRIDE instead when given), or none."""
    if override is not None:
        return ["--generations", str(override)]
    if "--generations" in flags:
        at = flags.index("--generations")
        return list(flags[at:at + 2])
    return []


def run_study(args):
    """Evolves a study's missing seeds one after another, each with every thread, resuming a run
    that was interrupted; copies each finished run's best.json and stats.csv to DOCS/<study>-seedN/
    (for a champion study, the runs of the study it ranks and each one's champion as best.json)."""
    study = next((s for s in RUNNABLE if s[1] == args.run), None)
    if study is None:
        sys.exit(f"bipedevo lasting: no study {args.run!r}; the studies: {', '.join(s[1] for s in RUNNABLE)}")
    try:
        seeds = parse_seeds(args.seeds)
    except ValueError as error:
        sys.exit(f"bipedevo lasting: --seeds {args.seeds!r}: {error} (give e.g. 1-6 or 1,3,5)")
    args.master = args.master or paths.program("bipedevo-master")
    if not os.access(args.master, os.X_OK):
        sys.exit(f"bipedevo lasting: no master at {args.master} (build first, or give --master)")
    controller, prefix, _, flags = study
    started = time.monotonic()
    compute = 0.0
    source = CHAMPION_OF.get(prefix, prefix)
    for seed in seeds:
        name = f"{source}-seed{seed}"
        out = os.path.join(args.runs, name)
        keep = os.path.join(args.docs, f"{prefix}-seed{seed}")
        if not os.path.exists(out) and os.path.exists(os.path.join(keep, "best.json")):
            # Committed by an earlier call whose run folder is gone (another machine, a new checkout).
            print(f"[lasting] {prefix}-seed{seed}: committed earlier ({keep})", flush=True)
            continue
        if os.path.exists(os.path.join(out, "best.json")):
            print(f"[lasting] {name}: finished earlier", flush=True)
        else:
            if os.path.exists(os.path.join(out, "checkpoint.json")):
                # The study's generations, so a copy of a shorter run of the same study goes on to them.
                command = [args.master, "--resume", out, *generations_flags(flags, args.generations)]
                print(f"[lasting] {name}: resuming {out}", flush=True)
            else:
                command = [args.master, "--controller", controller, "--seed", str(seed), *flags,
                           *generations_flags((), args.generations),
                           *initial_population(args.runs, args.docs, prefix, seed), "--out", out]
                print(f"[lasting] {name}: {' '.join(command[1:])}", flush=True)
            command += ["--local-threads", str(args.threads), "--status-bind", args.status_bind, "--log-level", "warn"]
            run_master(command)
        compute += run_wall_seconds(out)
        os.makedirs(keep, exist_ok=True)
        shutil.copyfile(os.path.join(out, "stats.csv"), os.path.join(keep, "stats.csv"))
        if source == prefix:
            shutil.copyfile(os.path.join(out, "best.json"), os.path.join(keep, "best.json"))
        else:
            best, _ = champion.champion(out, champion.LAST, champion.WALKS, champion.STEPS)
            champion.write(best, os.path.join(keep, "best.json"))
    print(f"[lasting] {prefix}: {len(seeds)} runs, {compute / 60:.1f} min of run time in all "
          f"({time.monotonic() - started:.0f} s this call); bests in {args.docs}/{prefix}-seedN/", flush=True)


def run_wall_seconds(out):
    """A run folder's wall time, cumulative over resumes: its timing.csv's, or for a run of
    islands (which has none of its own) its slowest island's, the islands running together."""
    tables = [os.path.join(out, "timing.csv")]
    if not os.path.exists(tables[0]):
        tables = glob.glob(os.path.join(out, "islands", "*", "timing.csv"))
    if not tables:
        sys.exit(f"bipedevo study: {out} has no timing.csv, nor islands with one: not a GA run's folder")
    walls = []
    for table in tables:
        with open(table, newline="") as f:
            walls.append(float(list(csv.DictReader(f))[-1]["wall_seconds"]))
    return max(walls)


def run_with_trace(genome, steps, scratch):
    trace = os.path.join(scratch, f"{steps}.csv")
    result = rerun.paper_test(genome, steps, trace)
    return result, gait.load(trace)


def measure(genome, curve=False):
    """Everything the report says of one best (with CURVE, its robustness over the gait cycle too)."""
    with tempfile.TemporaryDirectory() as scratch:
        test, test_columns = run_with_trace(genome, TEST_STEPS, scratch)
        long, long_columns = run_with_trace(genome, LONG_STEPS, scratch)
    robustness = rerun.robustness(genome, TEST_STEPS)
    return {"test": test, "test_gait": gait.analyse(test_columns, TEST_STEPS),
            "long": long, "long_gait": gait.analyse(long_columns, LONG_STEPS),
            "path": {"x": long_columns["waist_sagittal"][::20], "y": long_columns["waist_lateral"][::20]},
            "lateral": robustness["lateral"]["largest_force_withstood"],
            "frontal": robustness["frontal"]["largest_force_withstood"],
            "frictions": [f["friction_mu"] for f in robustness["friction"] if f["withstood_walking"]],
            "curve": robustness_curve.curve_of(genome, test, test_columns, threads=1) if curve else None}


def meets_preregistered_bar(row):
    """The held-out runs' bar: criterion v2 over LONG_STEPS and the curve's 90% level >= CURVE_BAR."""
    return row["long_gait"]["walks_v2"] and row["curve"] is not None and row["curve"]["level_90"] >= CURVE_BAR


def withstands(row, bar):
    """Whether a measured walker withstands the bar's lateral and frontal pushes."""
    return row["lateral"] >= bar["lateral"] and row["frontal"] >= bar["frontal"]


def lasts_and_withstands(row, bar):
    """Item 1's test of a measured walker: it walks stably over LONG_STEPS and withstands the bar."""
    return row["long_gait"]["walks_stably"] and withstands(row, bar)


def parse_bar(text):
    """'LATERAL/FRONTAL' -> the pushes (um ul/s^2) a walker must withstand."""
    try:
        lateral, frontal = (float(part) for part in text.split("/"))
    except ValueError:
        raise ValueError(f"--bar {text!r}: give LATERAL/FRONTAL, e.g. 40/30") from None
    if lateral < 0 or frontal < 0:
        raise ValueError(f"--bar {text!r}: pushes must be at least 0")
    return {"lateral": lateral, "frontal": frontal}


def measure_candidates(run, bar, jobs):
    """Measures each distinct best of RUN's last generations (python/bipedevo/studies/champion.py's candidates) by the
    report's tests and prints how many walk stably over LONG_STEPS steps and withstand BAR: the most
    any choice among them could reach (it picks by the tests themselves, so it bounds every
    post-selection rule from above and is no selection to count)."""
    candidates = sorted(champion.generation_bests(run, champion.LAST), key=lambda c: c["generation"])
    with tempfile.TemporaryDirectory() as scratch, concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        paths = []
        for k, candidate in enumerate(candidates):
            paths.append(os.path.join(scratch, f"{k}.json"))
            champion.write(candidate, paths[-1])
        rows = list(pool.map(measure, paths))
    passing = []
    for candidate, r in zip(candidates, rows):
        both = lasts_and_withstands(r, bar)
        if both:
            passing.append(candidate["generation"])
        print(f"generation {candidate['generation']}: {LONG_STEPS} steps {r['long']['stop']} at {r['long']['steps']}"
              f"{', walks stably' if r['long_gait']['walks_stably'] else ''}; pushes {r['lateral']:g} / {r['frontal']:g}"
              f"{'  <- both' if both else ''}", flush=True)
    print(f"[lasting] {run}: {len(passing)} of {len(candidates)} candidates walk stably over {LONG_STEPS} steps and "
          f"withstand {bar['lateral']:g} / {bar['frontal']:g}" + (f" (generations {seeds_text(passing)})" if passing else ""))
    return passing


def seeds_of(docs, study):
    found = []
    for name in os.listdir(docs):
        if name.startswith(study + "-seed") and name[len(study) + 5:].isdigit():
            if os.path.exists(os.path.join(docs, name, "best.json")):
                found.append(int(name[len(study) + 5:]))
    return sorted(found)


def median_text(values):
    return "-" if not values else f"{statistics.median(values):g}"


def posture(rows):
    knee, waist = gait.mean_posture(r["long_gait"]["v2"]["posture"] for r in rows)
    return f"{knee:.2f} / {waist:.2f}"


def curve_level(rows):
    return "-" if any(r["curve"] is None for r in rows) else median_text([r["curve"]["level_90"] for r in rows])


def veer(rows):
    values = [abs(r["long_gait"]["veer_second_half"]) for r in rows if r["long_gait"]["veer_second_half"] is not None]
    return "-" if not values else f"{statistics.mean(values):.3f}"


def pushes_figure(table, path):
    """One row per study (its folder prefix, as in the report's tables), each run a dot, the median a bar."""
    plt = figures.plt
    keys = [(c, s) for c, s, _, _ in STUDIES if (c, s) in table]
    fig, axes = plt.subplots(1, 2, figsize=(13, 1.4 + 0.22 * len(keys)), sharey=True)
    for ax, key in zip(axes, ["lateral", "frontal"]):
        for i, (controller, study) in enumerate(keys):
            values = [r[key] for r in table[(controller, study)]]
            jitter = [i + 0.1 * (j - (len(values) - 1) / 2) for j in range(len(values))]
            ax.scatter([max(v, 1) for v in values], jitter, s=14,
                       color="tab:blue" if controller == "decoupled" else "tab:orange")
            ax.plot([max(statistics.median(values), 1)] * 2, [i - 0.4, i + 0.4], color="k", lw=1.5)
        ax.set_xscale("log", base=2)
        ax.set_xticks([1, 2, 5, 10, 20, 40, 80, 160])
        ax.set_xticklabels(["none", "2", "5", "10", "20", "40", "80", "160"])
        ax.set_xlabel("10-step push (um ul/s^2)")
        ax.set_yticks(range(len(keys)))
        ax.set_yticklabels([study for _, study in keys], fontsize=6.5)
        ax.set_ylim(len(keys) - 0.5, -0.5)
        ax.set_title(f"largest {key} push withstood", fontsize=9)
        ax.grid(alpha=0.3)
    fig.suptitle("each run a dot (blue decoupled, orange global sensing), each study's median a bar", fontsize=9)
    return figures._save(fig, path)


def trajectories_figure(table, path):
    plt = figures.plt
    keys = [(c, s, label) for c, s, label, _ in STUDIES if (c, s) in table]
    columns = 4
    rows_n = (len(keys) + columns - 1) // columns
    fig, axes = plt.subplots(rows_n, columns, figsize=(4 * columns, 3.2 * rows_n), squeeze=False)
    for ax in axes.flat[len(keys):]:
        ax.axis("off")
    for ax, (controller, study, label) in zip(axes.flat, keys):
        for r in table[(controller, study)]:
            ax.plot(r["path"]["x"], r["path"]["y"], lw=0.8, label=f"seed {r['seed']}")
            ax.plot(r["path"]["x"][-1], r["path"]["y"][-1], "k.", ms=3)
        figures._top_down(ax, textwrap.fill(f"{controller}: {label}", 55))
        ax.title.set_fontsize(8)
        ax.legend(fontsize=5, ncol=2)
    return figures._save(fig, path)


def parser_of():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--docs", default=os.path.join(TOP, "data", "reproduction"))
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", help="markdown file (default: DOCS's pages folder, docs/ for data/, /lasting.md)")
    parser.add_argument("--run", metavar="STUDY",
                        help="instead of the report: evolve this study's runs (a study file's name), "
                             "resuming any interrupted one, and copy the bests to DOCS")
    parser.add_argument("--seeds", default="1-6", help="with --run: which seeds (default 1-6)")
    parser.add_argument("--runs", default="lasting-runs", help="with --run: the runs' folder (default lasting-runs)")
    parser.add_argument("--master", default=None, help="the master to run (default: the one bipedevo finds, bipedevo.paths)")
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1, help="with --run: evaluation threads")
    parser.add_argument("--generations", type=int, help="with --run: fewer generations than the paper's 300 (tests)")
    parser.add_argument("--status-bind", default="", help="with --run: the master's status socket (default: none)")
    parser.add_argument("--candidates", metavar="RUN",
                        help="instead of the report: measure each distinct best of this run's last generations "
                             "(python/bipedevo/studies/champion.py's candidates) against --bar")
    parser.add_argument("--bar", default="40/30", help="with --candidates: the pushes to withstand, LATERAL/FRONTAL")
    return parser


def main():
    parser = parser_of()
    args = parser.parse_args()
    if args.jobs < 1:
        parser.error(f"--jobs must be at least 1, got {args.jobs}")
    if args.candidates:
        try:
            measure_candidates(args.candidates, parse_bar(args.bar), args.jobs)
        except (ValueError, OSError) as error:
            sys.exit(f"bipedevo lasting: {error}")
        return 0
    if args.run:
        if args.threads < 1:
            parser.error(f"--threads must be at least 1, got {args.threads}")
        run_study(args)
        return 0
    report(args.docs, args.jobs, args.out or os.path.join(rerun.pages_of(args.docs), "lasting.md"))
    return 0


def measure_all(docs, studies, jobs):
    """{(controller, study): [row per committed seed]} of STUDIES' bests under DOCS, measured on JOBS threads."""
    work = [(c, s, seed) for c, s, _, _ in studies for seed in seeds_of(docs, s)]
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        futures = {key: pool.submit(measure, os.path.join(docs, f"{key[1]}-seed{key[2]}", "best.json"),
                                    key[1] in CURVED) for key in work}
        table = {}
        for (controller, study, seed), future in futures.items():
            row = future.result()
            row["seed"] = seed
            table.setdefault((controller, study), []).append(row)
    return table


def report(docs, jobs, out, studies=None):
    """Measures the bests of STUDIES (default: every judged study) under DOCS and writes the report
    to OUT ("-": standard output, without figures or JSON); returns the table."""
    started = time.monotonic()
    studies = STUDIES if studies is None else studies
    table = measure_all(docs, studies, jobs)
    if not table:
        sys.exit(f"bipedevo lasting: none of the studies' bests are under {docs}")
    present = [study for study in studies if (study[0], study[1]) in table]
    count = sum(len(rows) for rows in table.values())
    lines = header_lines(docs, count, time.monotonic() - started, jobs, present)
    lines += controller_tables(table, present)
    if out != "-":
        figure_dir = os.path.join(os.path.dirname(out), "figures")
        trajectories = trajectories_figure(table, os.path.join(figure_dir, "lasting-trajectories.png"))
        pushes = pushes_figure(table, os.path.join(figure_dir, "lasting-pushes.png"))
        lines += figure_lines(os.path.relpath(trajectories, os.path.dirname(out)),
                              os.path.relpath(pushes, os.path.dirname(out)))
    lines += per_run_lines(table, present)
    if out == "-":
        print("\n".join(lines))
        return table
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    write_json(table, os.path.join(docs, "lasting.json"))
    print(f"[lasting] {count} bests in {time.monotonic() - started:.0f} s; {out}", flush=True)
    return table


def header_lines(docs, count, seconds, jobs, present):
    where = os.path.relpath(docs, TOP)
    lines = [f"Generated by `bipedevo lasting` from the bests under {where}/ "
             f"({count} bests, {seconds:.0f} s with {jobs} job{'s' if jobs != 1 else ''}). Each best re-run with "
             f"the settings it records, evaluation noise off, for {TEST_STEPS} and for {LONG_STEPS} steps, each trace "
             "judged by `python/bipedevo/studies/gait.py`'s criteria v1 and v2 (docs/MODEL.md, \"Is it walking?\" and \"... Criterion v2\"); "
             "the bests of the headline pipelines, their references and the paper's protocol also pushed over the "
             "whole gait cycle (`python/bipedevo/studies/robustness_curve.py`: 8 phases x 3 strides x 4 directions per magnitude; "
             "docs/MODEL.md, \"Robustness over the gait cycle\"); pushes and frictions at one moment by "
             f"`bipedevo-robustness --steps {TEST_STEPS} --push-step {TEST_STEPS // 2}` (the Robustness section "
             "above; a friction counts here when the biped lasts 90% of its unchanged steps and also covers half "
             "its unchanged distance: a biped treading on the spot lasts too). The paper reports stable gait cycles in 5 of 6 decoupled runs (3 of them completing the 5000-step run) and all 6 global runs completing it, and tests "
             "nothing longer or pushed.", "",
             "How each study evolved (every run 300 generations of the paper's GA, population 200, unless its flags "
             "say otherwise; each study's file: studies/files/NAME.toml):", ""]
    return lines + [f"- {c}: {label} ({where}/{s}-seedN): {how_evolved(flags, s)}" for c, s, label, flags in present]


def bars_against(table, present, reference_of_study):
    """(controller, study): the pushes its bests must withstand, PUSH_FACTOR x its reference's medians."""
    bars = {}
    for controller, study, _, _ in present:
        reference = (controller, reference_of_study(controller, study))
        if reference in table:
            bars[(controller, study)] = {key: PUSH_FACTOR * statistics.median(r[key] for r in table[reference])
                                         for key in ("lateral", "frontal")}
    return bars


def bar_cell(table, bars, controller, study, count):
    bar = bars.get((controller, study))
    if bar is None:
        return "-"
    rows = table[(controller, study)]
    return f"{sum(count(r, bar) for r in rows)} of {len(rows)} (>= {bar['lateral']:g} / {bar['frontal']:g})"


def of(rows, test):
    return f"{sum(1 for r in rows if test(r))} of {len(rows)}"


# The rows of a controller's table: (label, cell(the study's rows)), before the push-bar rows.
COUNT_ROWS = [
    ("runs (seeds)", lambda rs: f"{len(rs)} ({seeds_text([r['seed'] for r in rs])})"),
    (f"walk stably, {TEST_STEPS}-step re-run", lambda rs: of(rs, lambda r: r["test_gait"]["walks_stably"])),
    (f"complete {LONG_STEPS} steps", lambda rs: of(rs, lambda r: r["long"]["stop"] == "completed")),
    (f"walk stably over {LONG_STEPS} steps", lambda rs: of(rs, lambda r: r["long_gait"]["walks_stably"])),
    (f"walk by criterion v2, {TEST_STEPS}-step re-run", lambda rs: of(rs, lambda r: r["test_gait"]["walks_v2"])),
    (f"walk by criterion v2 over {LONG_STEPS} steps", lambda rs: of(rs, lambda r: r["long_gait"]["walks_v2"])),
    (f"mean knee angle (rad) / waist height (leg lengths), {LONG_STEPS}-step re-run", lambda rs: posture(rs)),
    ("push withstood at 90% of the gait cycle's moments and directions (median, um ul/s^2)", lambda rs: curve_level(rs)),
    (f"walk by v2 over {LONG_STEPS} steps and withstand {CURVE_BAR:g} at 90% (the pre-registered bar)",
     lambda rs: "-" if any(r["curve"] is None for r in rs) else of(rs, meets_preregistered_bar)),
    ("largest lateral push withstood (median, um ul/s^2)", lambda rs: median_text([r["lateral"] for r in rs])),
    ("largest frontal push withstood (median)", lambda rs: median_text([r["frontal"] for r in rs])),
    ("frictions withstood walking of 7 (median; 90% of the steps and half the distance)",
     lambda rs: median_text([len(r["frictions"]) for r in rs])),
    (f"veer once settled ({LONG_STEPS}-step re-run, 2nd half, mean size)", lambda rs: veer(rs)),
]


def controller_tables(table, present):
    """One table per controller, a column per study."""
    # Against the noiseless selection with the study's inputs, and against the one the issue names
    # (REFERENCE: the reproduction's 5000-step departures), where the two differ.
    bars = bars_against(table, present, reference_of)
    issue_bars = bars_against(table, present, lambda controller, study: REFERENCE[controller])
    lines = []
    for controller in dict.fromkeys(c for c, _, _, _ in present):
        group = [study for study in present if study[0] == controller]
        lines += ["", f"**{controller}**", "", "| | " + " | ".join(label for _, _, label, _ in group) + " |",
                  "|---|" + "---|" * len(group)]

        def study_row(label, cell):  # cell(controller, study)
            lines.append(f"| {label} | " + " | ".join(cell(c, s) for c, s, _, _ in group) + " |")

        for label, cell in COUNT_ROWS:
            study_row(label, lambda c, s, cell=cell: cell(table[(c, s)]))
        if any((c, s) in bars for c, s, _, _ in group):
            study_row(f"withstand {PUSH_FACTOR}x the median pushes of the noiseless 5000-step bests with the same "
                      "inputs (lateral / frontal)", lambda c, s: bar_cell(table, bars, c, s, withstands))
            study_row(f"walk stably over {LONG_STEPS} steps and withstand those pushes",
                      lambda c, s: bar_cell(table, bars, c, s, lasts_and_withstands))
        if any(reference_of(c, s) != REFERENCE[c] and (c, s) in issue_bars for c, s, _, _ in group):
            study_row(f"walk stably over {LONG_STEPS} steps and withstand {PUSH_FACTOR}x the median pushes of "
                      f"the issue's noiseless 5000-step bests ({REFERENCE[controller]})",
                      lambda c, s: bar_cell(table, issue_bars, c, s, lasts_and_withstands))
        study_row(f"mean fitness at {TEST_STEPS} / {LONG_STEPS} steps (ul)",
                  lambda c, s: f"{statistics.mean(r['test']['fitness'] for r in table[(c, s)]):.2f} / "
                               f"{statistics.mean(r['long']['fitness'] for r in table[(c, s)]):.2f}")
    return lines


def figure_lines(trajectories, pushes):
    return ["", f"![Waist paths over {LONG_STEPS} steps]({trajectories})",
            f"*Waist paths of every best over {LONG_STEPS} steps, from above (a dot where each ends; each panel to its own scale).*", "",
            f"![Pushes withstood per run]({pushes})",
            "*The largest lateral and frontal push each best withstands (a dot per run).*"]


def per_run_lines(table, present):
    lines = ["", "Per run:", "",
             f"| study | seed | {TEST_STEPS} steps | over {LONG_STEPS} steps | v2 over {LONG_STEPS} steps | "
             "knee (rad) / waist (L) | lateral | frontal | 90% level over the cycle | frictions withstood walking | veer |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for c, s, label, _ in present:
        for r in sorted(table[(c, s)], key=lambda r: r["seed"]):
            v = r["long_gait"]["veer_second_half"]
            lines.append(
                f"| {c}: {label} | {r['seed']} | {r['test']['stop']} at {r['test']['steps']}"
                f"{', walks stably' if r['test_gait']['walks_stably'] else ''} | {r['long']['stop']} at {r['long']['steps']}"
                f"{', walks stably' if r['long_gait']['walks_stably'] else ''} | "
                f"{'walks' if r['long_gait']['walks_v2'] else 'no: ' + ', '.join(r['long_gait']['v2']['failed'])} | "
                f"{posture([r])} | {r['lateral']:g} | {r['frontal']:g} | {curve_level([r])} | "
                f"{', '.join(f'{f:g}' for f in r['frictions']) or 'none'} | {'-' if v is None else f'{v:.3f}'} |")
    return lines


def write_json(table, path):
    """Every best's verdicts, one record each (python/bipedevo/studies/results.py reads them)."""
    records = []
    for (controller, study), rows in table.items():
        for r in sorted(rows, key=lambda r: r["seed"]):
            records.append({
                "controller": controller, "study": study, "seed": r["seed"],
                "test": r["test"], "test_v1": r["test_gait"]["walks_stably"], "test_v2": r["test_gait"]["walks_v2"],
                "long": r["long"], "long_v1": r["long_gait"]["walks_stably"], "long_v2": r["long_gait"]["walks_v2"],
                "long_v2_failed": r["long_gait"]["v2"]["failed"], "posture": r["long_gait"]["v2"]["posture"],
                "lateral": r["lateral"], "frontal": r["frontal"], "frictions": r["frictions"],
                "curve": None if r["curve"] is None else {k: r["curve"][k] for k in ("level_90", "pushes", "frictions")}})
    with open(path, "w") as f:
        json.dump(records, f, indent=1)
        f.write("\n")

