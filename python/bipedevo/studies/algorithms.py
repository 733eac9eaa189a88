#!/usr/bin/python3
"""Other optimizers on bipedevo's workers: DEAP's CMA-ES and DEAP's GA (through the evaluation
service, python/bipedevo/examples/) beside the paper's GA and CMA-ES in C++ (bipedevo-master
--algorithm cmaes), the same budget of genome evaluations each, several seeds; the bests judged by
the gait criterion (python/bipedevo/studies/gait.py).

    bipedevo algorithms [--evaluations 6000] [--seeds 1 2 3] [--out data/algorithms]

Writes OUT/<algorithm>-seedN/{history.csv,best.json,gait.json}, OUT/summary.md (the tables) and
docs/images/algorithms.png (best fitness per evaluation). A run whose best.json exists is not
run again (the study resumes); --force re-runs. Uses a master + one worker per core.
"""
import argparse
import csv
import json
import os
import shutil
import statistics
import subprocess
import tempfile
import time

from .. import paths
from . import gait
from . import rerun
from ..client import Client
from ..examples import deap_cmaes, deap_ga
from ..examples.common import save_run

TOP = paths.top()
ALGORITHMS = ["paper-ga", "deap-cma-es", "deap-ga", "cpp-cma-es"]
LABELS = {"paper-ga": "paper's GA (bipedevo-master)", "deap-cma-es": "DEAP CMA-ES", "deap-ga": "DEAP GA (mu + lambda)",
          "cpp-cma-es": "CMA-ES in C++ (bipedevo-master --algorithm cmaes)"}
MASTER_RUNS = ("paper-ga", "cpp-cma-es")  # run by bipedevo-master itself, not through the service


def log(text):
    print(f"[algorithms] {text}", flush=True)


def paper_ga(folder, seed, evaluations, scratch):
    """The paper's GA with as many generations as the budget allows (200, then 100 new a generation)."""
    generations = 1 + max(0, (evaluations - 200) // 100)
    run = os.path.join(scratch, f"paper-seed{seed}")
    subprocess.run([paths.program("bipedevo-master"), "--seed", str(seed), "--generations", str(generations), "--local-threads",
                    str(os.cpu_count()), "--status-bind", "", "--out", run, "--log-level", "warn"], check=True)
    history, used = [], 0
    with open(os.path.join(run, "stats.csv")) as f:
        for row in csv.DictReader(f):
            used += int(row["evaluations"]) + int(row["cache_hits"])  # genomes scored, as a client counts them
            history.append((used, float(row["best"])))
    with open(os.path.join(run, "best.json")) as f:
        best = json.load(f)
    save_run(folder, history, best["genes"], best["fitness"], "decoupled", 2000, best["origin"])


def cpp_cmaes(folder, seed, evaluations, scratch):
    """CMA-ES in C++ with DEAP's settings (lambda 4 + 3 ln n, sigma 0.3, first mean uniform in [-0.5, 0.5])."""
    run = os.path.join(scratch, f"cmaes-seed{seed}")
    subprocess.run([paths.program("bipedevo-master"), "--algorithm", "cmaes", "--seed", str(seed), "--cmaes-evaluations",
                    str(evaluations), "--local-threads", str(os.cpu_count()), "--status-bind", "", "--out", run,
                    "--log-level", "warn"], check=True)
    with open(os.path.join(run, "cmaes.csv")) as f:
        history = [(int(r["evaluations"]), float(r["best_ever"])) for r in csv.DictReader(f)]
    with open(os.path.join(run, "best.json")) as f:
        best = json.load(f)
    save_run(folder, history, best["genes"], best["fitness"], "decoupled", 2000, best["origin"])
    shutil.copy(os.path.join(run, "cmaes.csv"), folder)


class Service:
    """A master --serve and one worker per core, for the DEAP runs."""

    def __enter__(self):
        self.scratch = tempfile.mkdtemp(prefix="bipedevo-algorithms-")
        workers = f"ipc://{self.scratch}/workers.ipc"
        self.endpoint = f"ipc://{self.scratch}/clients.ipc"
        self.master = subprocess.Popen([paths.program("bipedevo-master"), "--serve", "--bind", workers, "--client-bind",
                                        self.endpoint, "--status-bind", "", "--log-level", "warn"])
        self.workers = rerun.workers(workers, os.cpu_count())
        self.workers.__enter__()
        return self

    def __exit__(self, *exc):
        self.workers.__exit__(*exc)
        self.master.terminate()
        self.master.wait()
        shutil.rmtree(self.scratch, ignore_errors=True)


def judge(folder, scratch):
    """The best genome at the paper's horizon and at its 5000-step test, by the gait criterion."""
    genome = os.path.join(folder, "best.json")
    out = {}
    for steps in (2000, 5000):
        trace = os.path.join(scratch, "trace.csv")
        result = json.loads(subprocess.run([paths.program("bipedevo-worker"), "--eval", genome, "--steps", str(steps), "--trace", trace],
                                           check=True, capture_output=True, text=True).stdout.splitlines()[-1])
        g = gait.analyse(gait.load(trace), steps)
        out[str(steps)] = {"fitness": result["fitness"], "steps": result["steps"], "stop": result["stop"],
                           "walks_stably": bool(g["walks_stably"]), "alternation": g["alternation"],
                           "footfalls_second_half": [g["left"]["footfalls_second_half"],
                                                     g["right"]["footfalls_second_half"]],
                           "cycle_spread_rad": g["cycle_spread_rad"]}
    with open(os.path.join(folder, "gait.json"), "w") as f:
        json.dump(out, f, indent=1)
    return out


def read_history(folder):
    with open(os.path.join(folder, "history.csv")) as f:
        return [(int(r["evaluations"]), float(r["best"])) for r in csv.DictReader(f)]


def best_at(history, budget):
    return max((b for used, b in history if used <= budget), default=float("nan"))


def figure(out, runs, evaluations, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colors = {"paper-ga": "tab:blue", "deap-cma-es": "tab:red", "deap-ga": "tab:green", "cpp-cma-es": "tab:purple"}
    fig, ax = plt.subplots(figsize=(7.5, 4.2), dpi=110)
    for algorithm in ALGORITHMS:
        for k, seed in enumerate(runs[algorithm]):
            h = read_history(os.path.join(out, f"{algorithm}-seed{seed}"))
            ax.step([u for u, _ in h], [b for _, b in h], where="post", color=colors[algorithm], alpha=0.85,
                    label=LABELS[algorithm] if k == 0 else None)
    ax.set_xlim(0, evaluations)
    ax.set_xlabel("genomes evaluated")
    ax.set_ylabel("best fitness so far (ul walked in 2000 steps)")
    ax.set_title(f"Decoupled biped, {len(runs['paper-ga'])} seeds each, the same {evaluations} evaluations")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--evaluations", type=int, default=6000)
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--out", default=os.path.join(TOP, "data", "algorithms"))
    parser.add_argument("--figure", default=os.path.join(TOP, "docs", "images", "algorithms.png"))
    parser.add_argument("--force", action="store_true")
    args = parser.parse_args()
    started = time.monotonic()
    runs = {a: args.seeds for a in ALGORITHMS}
    scratch = tempfile.mkdtemp(prefix="bipedevo-algorithms-")
    try:
        todo = [(a, s) for a in ALGORITHMS for s in args.seeds
                if args.force or not os.path.exists(os.path.join(args.out, f"{a}-seed{s}", "best.json"))]
        for algorithm, seed in [t for t in todo if t[0] in MASTER_RUNS]:
            log(f"{algorithm} seed {seed}")
            run = paper_ga if algorithm == "paper-ga" else cpp_cmaes
            run(os.path.join(args.out, f"{algorithm}-seed{seed}"), seed, args.evaluations, scratch)
        deap = [t for t in todo if t[0] not in MASTER_RUNS]
        if deap:
            with Service() as service, Client(service.endpoint, timeout=60) as client:
                for algorithm, seed in deap:
                    log(f"{algorithm} seed {seed}")
                    module = deap_cmaes if algorithm == "deap-cma-es" else deap_ga
                    history, genes, fitness = module.run(client, seed, args.evaluations, progress=lambda _: None)
                    save_run(os.path.join(args.out, f"{algorithm}-seed{seed}"), history, genes, fitness, "decoupled",
                             2000, f"{algorithm} seed {seed}")
        rows = []
        for algorithm in ALGORITHMS:
            judged = []
            for seed in args.seeds:
                folder = os.path.join(args.out, f"{algorithm}-seed{seed}")
                judged.append((seed, best_at(read_history(folder), args.evaluations), judge(folder, scratch)))
            rows.append((algorithm, judged))
        figure(args.out, runs, args.evaluations, args.figure)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    write_summary(args, rows, time.monotonic() - started)


def gait_cell(j):
    spread = j["cycle_spread_rad"]
    spread = "-" if spread is None or spread != spread else f"{spread:.3f}"
    return f"{j['alternation']:.2f}, {j['footfalls_second_half'][0]}/{j['footfalls_second_half'][1]}, {spread}"


def write_summary(args, rows, wall):
    """OUT/summary.md (and standard output): each algorithm's bests and their gaits."""
    lines = [f"Produced by `bipedevo algorithms --evaluations {args.evaluations} --seeds "
             f"{' '.join(map(str, args.seeds))}` (this run: {wall / 60:.1f} min, including the runs it did not skip).",
             "", "| algorithm | best fitness per seed (mean) | walk stably at 2000 steps | at 5000 steps (paper's test) |",
             "|---|---|---|---|"]
    for algorithm, judged in rows:
        bests = ", ".join(f"{b:.2f}" for _, b, _ in judged)
        mean = statistics.mean(b for _, b, _ in judged)
        at2000 = sum(j["2000"]["walks_stably"] for _, _, j in judged)
        at5000 = sum(j["5000"]["walks_stably"] for _, _, j in judged)
        lines.append(f"| {LABELS[algorithm]} | {bests} ({mean:.2f}) | {at2000} of {len(judged)} | "
                     f"{at5000} of {len(judged)} |")
    lines += ["", "Per run: the best genome re-evaluated for 2000 and 5000 steps (stop reason and steps; by the gait "
              "criterion of python/bipedevo/studies/gait.py: alternation of footfalls, footfalls per foot in the second half (the "
              f"criterion asks for {gait.MIN_FOOTFALLS_PER_FOOT}), spread of the returns to the Poincare section "
              f"(at most {gait.MAX_CYCLE_SPREAD} rad)):", "",
              "| run | fitness | 2000 steps | alternation, footfalls L/R, spread | 5000 steps | alternation, footfalls L/R, spread |",
              "|---|---|---|---|---|---|"]
    for algorithm, judged in rows:
        for seed, b, j in judged:
            cells = []
            for s in ("2000", "5000"):
                cells += [f"{j[s]['stop']} {j[s]['steps']}, {'walks' if j[s]['walks_stably'] else 'does not walk'} stably",
                          gait_cell(j[s])]
            lines.append(f"| {algorithm}-seed{seed} | {b:.3f} | " + " | ".join(cells) + " |")
    with open(os.path.join(args.out, "summary.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))

