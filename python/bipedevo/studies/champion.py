#!/usr/bin/python3
"""A run's champion by post-evaluation: of the bests of its last generations (RUN/generations/),
the one that walks farthest on average over several long pushed walks whose pushes no generation
of the run drew. A noisy run's best of its last generation is the genome one draw favoured most
(the winner's curse); the champion is chosen on fresh draws, over a longer walk than the
selection's, and its file re-evaluates to its recorded fitness bit for bit (`bipedevo-worker
--eval CHAMPION`), its settings those of the post-evaluation.

  bipedevo champion RUN [--last 50] [--walks 10] [--steps 20000] [--out RUN/champion.json]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

from .. import paths
from . import gait


# The post-evaluation's defaults: the bests of the last LAST generations, WALKS pushed walks of STEPS steps.
LAST, WALKS, STEPS = 50, 10, 20000


def generation_bests(run, last):
    """The genome files of the last `last` generations, the latest file of each distinct genome."""
    folder = os.path.join(run, "generations")
    if not os.path.isdir(folder):
        raise ValueError(f"{run} has no generations/ folder (not a bipedevo-master run?)")
    names = sorted(n for n in os.listdir(folder) if n.endswith(".json") and n[:-5].isdigit())
    if not names:
        raise ValueError(f"{folder} holds no generation's best")
    distinct = {}
    for name in names[-last:]:
        with open(os.path.join(folder, name)) as f:
            genome = json.load(f)
        distinct[tuple(genome["genes"])] = genome  # later generations replace earlier ones
    return list(distinct.values())


def post_settings(genome, walks, steps, draw_round):
    """The genome's file with the post-evaluation's settings: `walks` noisy walks of `steps` steps
    drawn on `draw_round` and scored by their mean (whatever the run's --evaluation-trials-fitness),
    the run's noise (waist force, pushes, friction changes) otherwise as it was."""
    settings = genome["settings"]
    if all(settings.get(noise, 0) <= 0 for noise in gait.NOISE_SETTINGS):
        raise ValueError(f"{genome['origin']}: the run has no evaluation noise, pushes or friction changes to draw afresh")
    post = dict(genome, evaluation_steps=steps)
    post["settings"] = dict(settings, evaluation_noise_trials=walks, evaluation_noise_resample=True,
                            evaluation_noise_round=draw_round, evaluation_clean_trials=0,
                            evaluation_trials_fitness="mean")
    return post


def evaluate(genome, scratch, index):
    path = os.path.join(scratch, f"{index}.json")
    with open(path, "w") as f:
        json.dump(genome, f)
    done = subprocess.run([paths.program("bipedevo-worker"), "--eval", path], capture_output=True, text=True)
    if done.returncode != 0:
        raise ValueError(f"bipedevo-worker --eval failed on {genome['origin']}: {done.stderr.strip()}")
    return json.loads(done.stdout)


def champion(run, last, walks, steps, draw_round=None, jobs=2):
    """The champion's genome file (a dict) and every candidate's (generation, post-evaluation fitness)."""
    candidates = generation_bests(run, last)
    latest = max(c["generation"] for c in candidates)
    drawn = latest + 1  # generation g draws round g + 1 under --evaluation-noise-resample
    if draw_round is None:
        draw_round = drawn + 1
    if draw_round <= drawn:
        raise ValueError(f"round {draw_round} is one the run drew (1 to {drawn}): the post-evaluation's "
                         f"pushes must be fresh; give a round above {drawn}")
    posts = [post_settings(c, walks, steps, draw_round) for c in candidates]
    with tempfile.TemporaryDirectory() as scratch, ThreadPoolExecutor(jobs) as pool:
        results = list(pool.map(lambda k: evaluate(posts[k], scratch, k), range(len(posts))))
    scored = [(r["fitness"], p["generation"], p, r) for r, p in zip(results, posts)]
    fitness, _, best, result = max(scored, key=lambda s: (s[0], s[1]))  # ties: the later generation
    best = dict(best, fitness=fitness, steps=result["steps"], stop=result["stop"],
                origin=f"{best['origin']}; champion of {len(candidates)} distinct bests of generations "
                       f"{max(0, latest - last + 1)}-{latest} by {walks} pushed walks of {steps} steps (round {draw_round})",
                run_best_fitness=best["fitness"])
    return best, sorted((g, f) for f, g, _, _ in scored)


def write(best, path):
    with open(path, "w") as f:
        f.write(json.dumps(best, indent=2) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", help="a bipedevo-master run's folder")
    parser.add_argument("--last", type=int, default=LAST, help="how many of the last generations' bests compete")
    parser.add_argument("--walks", type=int, default=WALKS, help="noisy walks averaged for each")
    parser.add_argument("--steps", type=int, default=STEPS, help="steps of each walk")
    parser.add_argument("--round", type=int, help="the noise round drawn (default: the first the run did not draw)")
    parser.add_argument("--jobs", type=int, default=2, help="walks evaluated at once")
    parser.add_argument("--out", help="the champion's genome file (default RUN/champion.json)")
    args = parser.parse_args()
    for name in ("last", "walks", "steps", "jobs"):
        if getattr(args, name) < 1:
            sys.exit(f"bipedevo champion: --{name} must be at least 1, not {getattr(args, name)}")
    try:
        best, scores = champion(args.run, args.last, args.walks, args.steps, args.round, args.jobs)
    except (ValueError, KeyError, OSError) as error:
        sys.exit(f"bipedevo champion: {error}")
    for generation, fitness in scores:
        print(f"generation {generation}: {fitness:.4f}{'  <- champion' if generation == best['generation'] else ''}")
    out = args.out or os.path.join(args.run, "champion.json")
    write(best, out)
    print(f"champion: generation {best['generation']} genome {best['genome_id']}, {best['fitness']:.4f} ul "
          f"over {args.walks} walks of {args.steps} steps -> {out}")

