#!/usr/bin/python3
"""The paper's whole experiment: N runs per controller through the real master and workers
(deploy/local/run.sh), each run's best re-evaluated for 5000 steps, gait analysis, the figures,
and a REPRODUCTION.md generated from the measured data, all under runs/experiment/ unless told
(the committed data/reproduction and docs/REPRODUCTION.md only with --into-committed). Resumable: run it again after an
interruption and it goes on where it stopped (finished runs are kept, a stopped run resumes from
its checkpoint).

    bipedevo experiment [--runs 6] [--controllers decoupled,global,contralateral,monolithic]
        [--out runs/experiment] [--docs runs/experiment/reproduction] [--report runs/experiment/REPRODUCTION.md]
        [--reeval-steps 5000] [--workers N] [--as-islands] [-- bipedevo-master flags, e.g. --time-step-s 0.01]
    bipedevo experiment --refresh-included   (re-include lasting.md and discussion.md)

On a Slurm cluster, --slurm submits the same experiment and returns: each run is a job
(deploy/slurm/submit.sh; --nodes, --workers-per-node, --threads, --partition, --time per run),
and the re-evaluation, analysis, figures and report are one more job that depends on them all
(--dependency=afterok). --out (and --docs, --report) must be on a folder every node sees. Run
the same command again after an interruption (a job cancelled, a node lost): finished runs are
kept, the others are submitted again and resume from their checkpoints, and a new report job
replaces the old one. OUT/slurm-jobs.json records the jobs.

--as-islands runs each controller's seeds as one master run of islands without migration
(OUT/<controller>-islands, one job under --slurm): island k is, byte for byte, the run of seed
k + 1, and OUT/<controller>-seedN links to its folder.
"""
import argparse
import csv
import json
import os
import shlex
import shutil
import statistics
import subprocess
import sys
import time

from .. import paths
from . import figures
from . import gait
from . import rerun

TOP = paths.top()
# The paper's figures (Sec. 5), for the side-by-side table.
PAPER = {
    "decoupled": {"final_2000": "7-10", "mean_5000": 15.6, "best_5000": 24.34, "stable": "5 of 6",
                  "straightness": "trajectories often veered off sideways",
                  "radii": "lower leg 0.056, upper leg 0.097, waist 0.62 (outside the stated range)",
                  "initial": "[-0.57, 0.50, 0.62, 0.21, 0.10, 0.93]"},
    "global": {"final_2000": "similar to decoupled (7-10)", "mean_5000": 19.14, "best_5000": 25.1,
               "stable": "6 of 6", "straightness": "most trajectories more or less straight",
               "radii": "lower leg 0.057, upper leg 0.1, waist 0.13",
               "initial": "[0.00, -0.03, 0.62, -0.78, 0.61, 0.00]"},
}
# Controllers beyond the paper (its open questions): nothing to compare with.
NOT_IN_PAPER = {key: "not in the paper" for key in PAPER["decoupled"]}
PAPER_HOURS_PER_RUN = 3.5


def say(text):
    print(f"[experiment] {text}", flush=True)


def run_folder(out, controller, seed):
    return os.path.join(out, f"{controller}-seed{seed}")


def islands_folder(out, controller):
    return os.path.join(out, f"{controller}-islands")


def link_islands(out, controller, runs):
    """--as-islands: OUT/<controller>-seedN is island N-1 of the controller's one run of islands
    (bipedevo-master --islands RUNS --migration-interval 0 --seed 1: island k is, byte for byte,
    the single run of seed k + 1), a symbolic link, so that everything after evolving reads the
    runs where it always does."""
    os.makedirs(out, exist_ok=True)
    for seed in range(1, runs + 1):
        link = run_folder(out, controller, seed)
        target = os.path.join(f"{controller}-islands", "islands", f"{seed - 1:03d}")
        if os.path.islink(link) and os.readlink(link) == target:
            continue
        if os.path.lexists(link):
            sys.exit(f"bipedevo experiment: --as-islands: {link} exists and is not a link to {target} "
                     f"(a run made without --as-islands: give another --out)")
        os.symlink(target, link)


def islands_flags(runs):
    return ["--islands", str(runs), "--migration-interval", "0"]


def evolve_islands(out, controller, runs, workers, master_flags):
    """--as-islands: the controller's seeds 1..RUNS as one run of islands (resumed if stopped)."""
    link_islands(out, controller, runs)
    folder = islands_folder(out, controller)
    if os.path.exists(os.path.join(folder, "best.json")):
        say(f"{controller} seeds 1-{runs} (islands): done already")
        return
    say(f"{controller} seeds 1-{runs}: evolving as one run of {runs} islands")
    command = ["bash", os.path.join(TOP, "deploy", "local", "run.sh"), "--controller", controller, "--seed", "1",
               "--out", folder]
    if workers:
        command += ["--workers", str(workers)]
    subprocess.run(command + ["--", *islands_flags(runs)] + master_flags, check=True)


def evolve(out, controller, seed, workers, master_flags):
    """One GA run through deploy/local/run.sh (which resumes a stopped run)."""
    folder = run_folder(out, controller, seed)
    if os.path.exists(os.path.join(folder, "best.json")):
        say(f"{controller} seed {seed}: done already")
        return folder
    say(f"{controller} seed {seed}: evolving")
    command = ["bash", os.path.join(TOP, "deploy", "local", "run.sh"), "--controller", controller, "--seed",
               str(seed), "--out", folder]
    if workers:
        command += ["--workers", str(workers)]
    subprocess.run(command + ["--"] + master_flags, check=True)
    return folder


def slurm_submit(args, master_flags):
    """Submits every unfinished run as a job and the analysis as a job depending on them all."""
    os.makedirs(args.out, exist_ok=True)
    record_path = os.path.join(args.out, "slurm-jobs.json")
    record = {"runs": {}, "report": None}
    if os.path.exists(record_path):
        with open(record_path) as f:
            record = json.load(f)
    queued = set(subprocess.run(["squeue", "-h", "-o", "%i"], check=True, capture_output=True,
                                text=True).stdout.split())
    if record.get("report") in queued:
        subprocess.run(["scancel", record["report"]], check=True)
        say(f"cancelled the previous report job {record['report']} (a new one follows)")
    runs = []
    for controller in args.controllers:
        if args.as_islands:
            link_islands(args.out, controller, args.runs)
            folder = islands_folder(args.out, controller)
            name = f"{controller}-islands"
            if os.path.exists(os.path.join(folder, "best.json")):
                say(f"{name}: done already")
                continue
            if record["runs"].get(name) in queued:
                say(f"{name}: job {record['runs'][name]} is still queued or running")
                runs.append(record["runs"][name])
                continue
            command = ["bash", os.path.join(TOP, "deploy", "slurm", "submit.sh"), "--out", folder,
                       "--nodes", str(args.nodes), "--workers-per-node", str(args.workers_per_node),
                       "--threads", str(args.threads), "--port", str(args.port + 2 * args.controllers.index(controller))]
            if args.partition:
                command += ["--partition", args.partition]
            if args.time:
                command += ["--time", args.time]
            command += ["--", "--controller", controller, "--seed", "1", *islands_flags(args.runs)] + master_flags
            job = subprocess.run(command, check=True, capture_output=True, text=True).stdout.strip().split(";")[0]
            record["runs"][name] = job
            runs.append(job)
            say(f"{name}: job {job}{' (resumes)' if os.path.isdir(os.path.join(folder, 'islands')) else ''}")
            continue
        for seed in range(1, args.runs + 1):
            folder = run_folder(args.out, controller, seed)
            name = f"{controller}-seed{seed}"
            if os.path.exists(os.path.join(folder, "best.json")):
                say(f"{name}: done already")
                continue
            if record["runs"].get(name) in queued:
                say(f"{name}: job {record['runs'][name]} is still queued or running")
                runs.append(record["runs"][name])
                continue
            command = ["bash", os.path.join(TOP, "deploy", "slurm", "submit.sh"), "--out", folder,
                       "--nodes", str(args.nodes), "--workers-per-node", str(args.workers_per_node),
                       "--threads", str(args.threads),
                       "--port", str(args.port + 2 * (args.controllers.index(controller) * args.runs + seed - 1))]
            if args.partition:
                command += ["--partition", args.partition]
            if args.time:
                command += ["--time", args.time]
            command += ["--", "--controller", controller, "--seed", str(seed)] + master_flags
            job = subprocess.run(command, check=True, capture_output=True, text=True).stdout.strip().split(";")[0]
            record["runs"][name] = job
            runs.append(job)
            say(f"{name}: job {job}{' (resumes its checkpoint)' if os.path.exists(os.path.join(folder, 'checkpoint.json')) else ''}")
    analyse = [sys.executable, "-m", "bipedevo", "experiment", "--analyse-only", "--runs", str(args.runs), "--controllers",
               ",".join(args.controllers), "--out", os.path.abspath(args.out), "--docs", os.path.abspath(args.docs),
               "--report", os.path.abspath(args.report), "--reeval-steps", str(args.reeval_steps), "--"] + master_flags
    sbatch = ["sbatch", "--parsable", "--job-name=bipedevo-report", "--ntasks=1", "--chdir", TOP,
              "--output", os.path.join(os.path.abspath(args.out), "report-%j.out")]
    if runs:
        sbatch.append("--dependency=afterok:" + ":".join(runs))
    if args.partition:
        sbatch += ["--partition", args.partition]
    report_job = subprocess.run(sbatch + ["--wrap", shlex.join(analyse)], check=True,
                                capture_output=True, text=True).stdout.strip().split(";")[0]
    record["report"] = report_job
    with open(record_path, "w") as f:
        json.dump(record, f, indent=1)
    say(f"report: job {report_job}{', after ' + ', '.join(runs) if runs else ''}; output in {args.out}")
    print(report_job)
    return 0


def reevaluate(folder, steps):
    """The best genome for `steps` steps, with its trace: the paper's test, so without evaluation noise."""
    trace = os.path.join(folder, f"best-{steps}.csv")
    result_path = os.path.join(folder, f"best-{steps}.json")
    if not os.path.exists(result_path):
        result = rerun.paper_test(os.path.join(folder, "best.json"), steps, trace)
        with open(result_path, "w") as f:
            json.dump(result, f)
    with open(result_path) as f:
        return json.load(f), trace


def robustness(folder, steps):
    """Pushes and friction changes against the best (bipedevo-robustness), cached in the folder."""
    path = os.path.join(folder, f"robustness-{steps}.json")
    if not os.path.exists(path):
        with open(path, "w") as f:
            json.dump(rerun.robustness(os.path.join(folder, "best.json"), steps), f)
    with open(path) as f:
        return json.load(f)


def summarise(out, controllers, runs, reeval_steps, docs):
    """Per-run figures and numbers; the per-controller figures; returns the report's data."""
    data = {}
    figure_dir = os.path.join(docs, "figures")
    for controller in controllers:
        entries = []
        for seed in range(1, runs + 1):
            folder = run_folder(out, controller, seed)
            with open(os.path.join(folder, "best.json")) as f:
                best = json.load(f)
            result, trace_path = reevaluate(folder, reeval_steps)
            columns = gait.load(trace_path)
            analysis = gait.analyse(columns, reeval_steps)
            with open(os.path.join(folder, "timing.csv")) as f:
                wall = float(list(csv.DictReader(f))[-1]["wall_seconds"])
            entries.append({"seed": seed, "folder": folder, "best": best, "result": result, "gait": analysis,
                            "columns": columns, "wall_seconds": wall,
                            "robustness": robustness(folder, reeval_steps)})
            target = os.path.join(docs, f"{controller}-seed{seed}")
            os.makedirs(target, exist_ok=True)
            shutil.copy(os.path.join(folder, "best.json"), os.path.join(target, "best.json"))
            shutil.copy(os.path.join(folder, "stats.csv"), os.path.join(target, "stats.csv"))
            with open(os.path.join(target, "gait.json"), "w") as f:
                json.dump({"reevaluation": result, "gait": analysis}, f, indent=2)
        label = figures.LABELS.get(controller, controller)
        figs = {
            "fitness": figures.fitness_curves([(f"seed {e['seed']}", os.path.join(e["folder"], "stats.csv"))
                                               for e in entries], f"Best fitness per generation, {label}",
                                              os.path.join(figure_dir, f"{controller}-fitness.png")),
            "trajectories": figures.trajectories([(f"seed {e['seed']}", e["columns"]) for e in entries],
                                                 f"Waist trajectories of each run's best, {reeval_steps} steps, {label}",
                                                 os.path.join(figure_dir, f"{controller}-trajectories.png")),
        }
        top = max(entries, key=lambda e: e["result"]["fitness"])
        name = f"{controller}-seed{top['seed']}"
        figs["body"] = figures.body(os.path.join(top["folder"], "best.json"), f"Best biped, {label}",
                                    os.path.join(figure_dir, f"{name}-body.png"))
        figs["footprints"] = figures.footprints(top["columns"], f"Footprints, best {label} (seed {top['seed']})",
                                                os.path.join(figure_dir, f"{name}-footprints.png"))
        figs["contacts"] = figures.contact_timeline(top["columns"], f"Foot contacts, best {label}",
                                                    os.path.join(figure_dir, f"{name}-contacts.png"))
        figs["phase"] = figures.phase_plots(top["columns"], f"Steady-state phase plots, best {label}",
                                            os.path.join(figure_dir, f"{name}-phase.png"))
        figs["motor"] = figures.motor_outputs(top["columns"], f"Right leg motor neuron outputs, best {label}",
                                              os.path.join(figure_dir, f"{name}-motor.png"))
        figs["walker"] = figures.walker_gif(os.path.join(top["folder"], "best.json"), reeval_steps,
                                            os.path.join(figure_dir, f"{name}-walker.gif"))
        # Every run's own set, beside its genome.
        for e in entries:
            figures.run_set(e["columns"], os.path.join(e["folder"], "best.json"), f"{controller} seed {e['seed']}",
                            os.path.join(docs, f"{controller}-seed{e['seed']}"))
        for e in entries:
            del e["columns"]
        data[controller] = {"entries": entries, "figures": figs, "top": top["seed"]}
    return data



def morphology_text(genome_path):
    m = figures.describe(genome_path)["morphology"]
    return (f"lower leg {m['lower_leg_radius_ul']:.3f}, upper leg {m['upper_leg_radius_ul']:.3f}, "
            f"waist {m['waist_radius_ul']:.3f}")


def top_genome(d):
    """The best.json of a controller's best run."""
    return os.path.join(next(e for e in d["entries"] if e["seed"] == d["top"])["folder"], "best.json")


def initial_text(genome_path):
    commands = figures.describe(genome_path)["initial_commands"]
    return "[" + ", ".join(f"{c['gene']:.2f}" for c in commands) + "]"


RESULTS_BEGIN, RESULTS_END = "<!-- results:begin (python/bipedevo/studies/results.py) -->", "<!-- results:end -->"
INCLUDED_HEADINGS = ("## Lasting walkers (beyond the paper)", "## Discussion")


def report_relative(args, path):
    """`path` as the report links it."""
    return os.path.relpath(path, os.path.dirname(os.path.abspath(args.report)))


def included_sections(args):
    """The report's closing sections, from the pages about the runs under --docs (rerun.pages_of:
    docs/reproduction for the committed data/reproduction): bipedevo lasting's table and the
    hand-written discussion."""
    lines = []
    pages = rerun.pages_of(args.docs)
    lasting = os.path.join(pages, "lasting.md")
    if os.path.exists(lasting):
        with open(lasting) as f:  # its figure links are relative to the pages' folder
            text = f.read().replace("](figures/", f"]({report_relative(args, os.path.join(pages, 'figures'))}/")
        lines += [INCLUDED_HEADINGS[0], "", text]
    discussion = os.path.join(pages, "discussion.md")
    if os.path.exists(discussion):
        with open(discussion) as f:
            lines += [INCLUDED_HEADINGS[1], "", f.read()]
    return lines


def refresh_included(args):
    """Rewrites only the included sections of an existing report (after python/bipedevo/studies/lasting.py or an
    edit of the discussion), keeping what the runs produced."""
    if not os.path.exists(args.report):
        sys.exit(f"bipedevo experiment: no report {args.report} to refresh (run the experiment first)")
    with open(args.report) as f:
        text = f.read()
    cuts = [i for i in (text.find("\n" + h + "\n") for h in INCLUDED_HEADINGS) if i >= 0]
    if not cuts:
        sys.exit(f"bipedevo experiment: {args.report} has no included sections to refresh")
    with open(args.report, "w") as f:
        f.write(text[:min(cuts) + 1] + "\n".join(included_sections(args)) + "\n")


def report_header(data, args, wall_seconds, master_flags):
    return ["# Reproduction of Paul, *Bilateral Decoupling in the Neural Control of Biped Locomotion*", "",
            "Generated by `python/bipedevo/studies/experiment.py` from the measured data; do not edit by hand "
            "(it includes `docs/reproduction/lasting.md`, made by `python/bipedevo/studies/lasting.py`, and the discussion, "
            "`docs/reproduction/discussion.md`).", "",
            f"Command: `bipedevo experiment --runs {args.runs} --controllers "
            f"{','.join(args.controllers)} --reeval-steps {args.reeval_steps}"
            + (" -- " + " ".join(master_flags) if master_flags else "") + "`", "",
            f"Machine: {os.cpu_count()} cores; whole experiment {wall_seconds / 60:.1f} min wall time "
            f"(the paper: ~{PAPER_HOURS_PER_RUN} h per run). Evolution wall time per controller "
            f"({args.runs} runs each, from each run's timing.csv): "
            + ", ".join(f"{c} {sum(e['wall_seconds'] for e in d['entries']) / 60:.1f} min" for c, d in data.items())
            + ".", "",
            # The results page's summary, filled in by python/bipedevo/studies/results.py from every study's data.
            RESULTS_BEGIN, "(`bipedevo results` writes the summary of every study here.)", RESULTS_END, ""]


def side_by_side(data, args):
    lines = ["## Side by side", "", "| | " + " | ".join(f"paper: {c} | ours: {c}" for c in data) + " |",
             "|---|" + "---|---|" * len(data)]

    def row(name, paper_key, ours):
        cells = []
        for controller, d in data.items():
            cells += [str(PAPER.get(controller, NOT_IN_PAPER)[paper_key]), ours(d)]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")

    def fit(e):
        return e["result"]["fitness"]
    row("final fitness of the evolved best (ul, 2000 steps in the paper)", "final_2000",
        lambda d: f"{min(e['best']['fitness'] for e in d['entries']):.2f} - "
                  f"{max(e['best']['fitness'] for e in d['entries']):.2f}")
    row(f"mean {args.reeval_steps}-step fitness (ul)", "mean_5000",
        lambda d: f"{statistics.mean(fit(e) for e in d['entries']):.2f}")
    row(f"best {args.reeval_steps}-step fitness (ul)", "best_5000",
        lambda d: f"{max(fit(e) for e in d['entries']):.2f}")
    row("runs that walk stably (python/bipedevo/studies/gait.py)", "stable",
        lambda d: f"{sum(e['gait']['walks_stably'] for e in d['entries'])} of {len(d['entries'])}")
    row("straightness (net / path length, mean)", "straightness",
        lambda d: f"{statistics.mean(e['gait']['straightness'] for e in d['entries']):.3f}")
    row("veer once settled (sideways per forward ul, 2nd half, mean)", "straightness",
        lambda d: gait.veer_text([e["gait"] for e in d["entries"]]))
    row("best biped's radii (ul)", "radii",
        lambda d: morphology_text(top_genome(d)))
    row("best biped's initial commands (LK, LR, LP, RP, RR, RK)", "initial",
        lambda d: initial_text(top_genome(d)))
    return lines + [""]


def every_run(data, args):
    lines = ["## Every run", "",
             f"| controller | seed | 2000-step fitness | {args.reeval_steps}-step fitness | ended | steps | "
             "alternation, 2nd half (whole) | hip phase lag (deg) | straightness | lateral drift (ul) | cycle spread (rad) | "
             "walks stably | wall time (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for controller, d in data.items():
        for e in d["entries"]:
            g = e["gait"]
            lag = "-" if g["hip_pitch_phase_lag_deg"] is None else f"{g['hip_pitch_phase_lag_deg']:.0f}"
            spread = "-" if g["cycle_spread_rad"] is None else f"{g['cycle_spread_rad']:.3f}"
            genome = report_relative(args, os.path.join(args.docs, f"{controller}-seed{e['seed']}", "best.json"))
            lines.append(f"| {controller} | [{e['seed']}]({genome}) | "
                         f"{e['best']['fitness']:.2f} | {e['result']['fitness']:.2f} | {e['result']['stop']} | "
                         f"{e['result']['steps']} | {g['alternation']:.2f} ({g['alternation_whole_trace']:.2f}) | {lag} | {g['straightness']:.3f} | "
                         f"{g['lateral_drift_ul']:.2f} | {spread} | {'yes' if g['walks_stably'] else 'no'} | "
                         f"{e['wall_seconds']:.0f} |")
    return lines + ["", "Re-run any best biped: `build/worker/bipedevo-worker --eval data/reproduction/<run>/best.json "
                    f"--steps {args.reeval_steps} --trace trace.csv`, then `bipedevo gait trace.csv "
                    f"--steps {args.reeval_steps}`.", ""]


def robustness_section(data):
    lines = ["## Robustness (beyond the paper)", "",
             "Each best, under `bipedevo-robustness`: a push on the waist for 10 steps halfway through its "
             "walk, both directions, forces 2, 5, 10, 20, 40, 80, 160 um ul/s^2 in turn (the body weighs "
             "about 7 um, so 160 for 10 steps of 0.004 s changes its speed by about 0.9 ul/s); a push is "
             "withstood when the biped is still going 500 steps later (or as long as it went unpushed). "
             "And the ground friction scaled by 0.5-1.5: withstood when the biped lasts 90% of its "
             "unchanged run.", "",
             "| controller | seed | baseline | largest lateral push withstood | largest frontal push withstood | "
             "frictions withstood |", "|---|---|---|---|---|---|"]
    for controller, d in data.items():
        for e in d["entries"]:
            r = e["robustness"]
            frictions = ", ".join(f"{f['friction_mu']:.2f}" for f in r["friction"] if f["withstood"]) or "none"
            lines.append(f"| {controller} | {e['seed']} | {r['baseline']['steps']} steps, {r['baseline']['stop']}; "
                         f"push at step {r['push_step']} | "
                         f"{r['lateral']['largest_force_withstood']:g} | {r['frontal']['largest_force_withstood']:g} | "
                         f"{frictions} |")
    return lines


FIGURE_CAPTIONS = [("fitness", "Best fitness per generation (paper Fig. 4 / 11)"),
                   ("trajectories", "Trajectories of each run's best (Fig. 5 / 12)"),
                   ("body", "The best biped's body (Fig. 6 / 13)"),
                   ("footprints", "Footprints of the best (Fig. 7 / 14)"),
                   ("contacts", "Foot contacts of the best (Fig. 8 / 15)"),
                   ("phase", "Steady-state phase plots of the best (Fig. 9 / 16)"),
                   ("motor", "Motor neuron outputs of the best (Fig. 10 / 17)")]


def figures_section(data, args):
    lines = ["", "## Figures", ""]
    for controller, d in data.items():
        lines += [f"### {controller}", ""]
        walker = ("walker", f"The best walker, {args.reeval_steps} steps (3D replay: bipedevo-worker --eval G --replay walk.html)")
        for key, caption in [walker] + FIGURE_CAPTIONS:
            lines += [f"![{caption}]({report_relative(args, d['figures'][key])})", f"*{caption}*", ""]
    return lines


def report(data, args, wall_seconds, master_flags):
    lines = (report_header(data, args, wall_seconds, master_flags) + side_by_side(data, args) + every_run(data, args)
             + robustness_section(data) + figures_section(data, args) + included_sections(args))
    os.makedirs(os.path.dirname(os.path.abspath(args.report)), exist_ok=True)
    with open(args.report, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=6)
    parser.add_argument("--controllers", default="decoupled,global,contralateral,monolithic")
    parser.add_argument("--out", default=os.path.join(TOP, "runs", "experiment"))
    parser.add_argument("--docs", default=os.path.join(TOP, "runs", "experiment", "reproduction"),
                        help="where the bests, figures and tables go (the committed ones only with --into-committed)")
    parser.add_argument("--report", default=os.path.join(TOP, "runs", "experiment", "REPRODUCTION.md"))
    parser.add_argument("--into-committed", action="store_true",
                        help="allow --docs or --report to name the committed results (data/reproduction, docs/REPRODUCTION.md)")
    parser.add_argument("--reeval-steps", type=int, default=5000)
    parser.add_argument("--workers", type=int, default=0)
    parser.add_argument("--slurm", action="store_true", help="submit to Slurm and return (see above)")
    parser.add_argument("--nodes", type=int, default=1, help="with --slurm: nodes per run")
    parser.add_argument("--workers-per-node", type=int, default=1, help="with --slurm: worker processes per node")
    parser.add_argument("--threads", type=int, default=os.cpu_count(), help="with --slurm: threads per worker")
    parser.add_argument("--partition", default="", help="with --slurm: the partition")
    parser.add_argument("--time", default="", help="with --slurm: each run's time limit (HH:MM:SS)")
    parser.add_argument("--port", type=int, default=5555, help="with --slurm: first master port (runs use the next ones)")
    parser.add_argument("--refresh-included", action="store_true",
                        help="only rewrite the report's included sections (lasting.md, discussion.md)")
    parser.add_argument("--as-islands", action="store_true",
                        help="each controller's seeds 1..RUNS as one master run of islands without migration "
                             "(byte for byte the separate runs; one master and one worker pool per controller)")
    parser.add_argument("--analyse-only", action="store_true",
                        help="only re-evaluate, analyse and report (every run must be done)")
    argv = sys.argv[1:]
    master_flags = []
    if "--" in argv:
        master_flags = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    args = parser.parse_args(argv)
    args.controllers = [c for c in args.controllers.split(",") if c]
    for c in args.controllers:
        if c not in figures.LABELS:
            parser.error(f"controller must be one of {', '.join(figures.LABELS)}, got {c!r}")
    if args.runs < 1:
        parser.error(f"--runs must be at least 1, got {args.runs}")
    committed = {os.path.realpath(os.path.join(TOP, "data", "reproduction")), os.path.realpath(os.path.join(TOP, "docs", "reproduction")),
                 os.path.realpath(os.path.join(TOP, "docs", "REPRODUCTION.md"))}
    for flag, path in (("--docs", args.docs), ("--report", args.report)):
        if os.path.realpath(path) in committed and not args.into_committed:
            parser.error(f"{flag} {path} is the committed results; writing over them needs --into-committed")
    if args.refresh_included:
        refresh_included(args)
        return 0
    started = time.monotonic()
    if not args.analyse_only:
        subprocess.run(["bash", os.path.join(TOP, "tools", "build.sh")], check=True, stdout=subprocess.DEVNULL)
    if args.slurm:
        return slurm_submit(args, master_flags)
    for controller in args.controllers:
        if args.as_islands and not args.analyse_only:
            evolve_islands(args.out, controller, args.runs, args.workers, master_flags)
            continue
        for seed in range(1, args.runs + 1):
            if args.analyse_only:
                if not os.path.exists(os.path.join(run_folder(args.out, controller, seed), "best.json")):
                    parser.error(f"--analyse-only: {controller} seed {seed} is not done ({run_folder(args.out, controller, seed)})")
            else:
                evolve(args.out, controller, seed, args.workers, master_flags)
    say("re-evaluating, analysing, drawing")
    data = summarise(args.out, args.controllers, args.runs, args.reeval_steps, args.docs)
    wall = time.monotonic() - started
    # The wall time of the evolution itself, from each run's own record (survives resumption).
    evolution_seconds = sum(e["wall_seconds"] for d in data.values() for e in d["entries"])
    report(data, args, max(wall, evolution_seconds), master_flags)
    with open(os.path.join(args.docs, "summary.json"), "w") as f:
        json.dump({c: [{k: e[k] for k in ("seed", "result", "gait", "wall_seconds", "robustness")} for e in d["entries"]]
                   for c, d in data.items()}, f, indent=2)
    say(f"done in {wall:.0f} s; report: {args.report}")
    return 0

