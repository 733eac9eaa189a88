"""What the examples share: clipping genes to their range, writing a run's results, the command line."""
import argparse
import csv
import json
import os


def clip(genes):
    return [min(1.0, max(-1.0, float(g))) for g in genes]


def save_run(folder, history, genes, fitness, controller, steps, origin):
    """history.csv (evaluations, best so far) and best.json (a genome file for bipedevo-worker --eval)."""
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "history.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["evaluations", "best"])
        w.writerows((used, repr(best)) for used, best in history)
    with open(os.path.join(folder, "best.json"), "w") as f:
        json.dump({"controller": controller, "genes": list(genes), "fitness": fitness, "evaluation_steps": steps,
                   "origin": origin}, f, indent=1)


def main(doc, run, label):
    """The examples' command line: --connect, --seed, --evaluations, --steps, --out."""
    from bipedevo.client import Client
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--connect", default="tcp://127.0.0.1:5557")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--evaluations", type=int, default=6000)
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--out", help="folder for history.csv and best.json")
    args = parser.parse_args()
    with Client(args.connect) as client:
        history, genes, fitness = run(client, args.seed, args.evaluations, steps=args.steps)
    if args.out:
        save_run(args.out, history, genes, fitness, "decoupled", args.steps, f"{label} seed {args.seed}")
