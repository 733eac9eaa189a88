#!/usr/bin/python3
"""DEAP's CMA-ES (deap.cma) evolving the decoupled biped through bipedevo's evaluation service.

    /usr/bin/python3 python/bipedevo/examples/deap_cmaes.py --connect tcp://127.0.0.1:5557 --seed 1 --evaluations 6000

CMA-ES samples unbounded genes; each genome is clipped to [-1, 1] to be evaluated and the
strategy is told the clipped genome's fitness (it keeps its own unclipped samples). Fitness is
maximised. Prints (evaluations, best so far) per generation; --out writes the history (CSV) and
the best genome (a genome file, re-evaluable with bipedevo-worker --eval).
"""

import numpy as np
from deap import base, cma, creator

from bipedevo import controllers
from bipedevo.examples.common import clip, main

if not hasattr(creator, "FitnessMax"):
    creator.create("FitnessMax", base.Fitness, weights=(1.0,))
    creator.create("Individual", list, fitness=creator.FitnessMax)


def run(client, seed, evaluations, controller="decoupled", steps=2000, sigma=0.3, lambda_=None, progress=print,
        **model):
    """Returns (history [(evaluations, best)], best genes, best fitness)."""
    n = controllers.genes(controller)
    np.random.seed(seed)  # deap.cma draws from numpy's global generator
    centroid = np.random.uniform(-0.5, 0.5, n)
    strategy = cma.Strategy(centroid=list(centroid), sigma=sigma, **({"lambda_": lambda_} if lambda_ else {}))
    toolbox = base.Toolbox()
    toolbox.register("generate", strategy.generate, creator.Individual)
    toolbox.register("update", strategy.update)
    best, history, used = None, [], 0
    while used < evaluations:
        population = toolbox.generate()
        genomes = [clip(ind) for ind in population]
        fitnesses = client.evaluate(genomes, controller, steps, **model)
        for ind, genes, f in zip(population, genomes, fitnesses):
            ind.fitness.values = (f,)
            if best is None or f > best[1]:
                best = (genes, f)
        toolbox.update(population)
        used += len(population)
        history.append((used, best[1]))
        progress(f"cma-es seed {seed}: {used} evaluations, best {best[1]:.3f}")
    return history, best[0], best[1]


if __name__ == "__main__":
    main(__doc__, run, "deap cma-es")
