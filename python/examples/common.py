"""What the examples share: clipping genes to their range, and writing a run's results."""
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
