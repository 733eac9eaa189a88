#!/usr/bin/python3
"""DEAP's own GA ((mu + lambda), tournament selection, two-point crossover, Gaussian mutation)
evolving the decoupled biped through bipedevo's evaluation service.

    /usr/bin/python3 python/bipedevo/examples/deap_ga.py --connect tcp://127.0.0.1:5557 --seed 1 --evaluations 6000

Genes stay in [-1, 1] (mutants are clipped). Only new individuals are evaluated, as DEAP does;
the service's cache answers exact repeats. --out writes the history (CSV) and the best genome.
"""
import random

from deap import base, creator, tools

from bipedevo import controllers
from bipedevo.examples.common import clip, main

if not hasattr(creator, "FitnessMax"):
    creator.create("FitnessMax", base.Fitness, weights=(1.0,))
    creator.create("Individual", list, fitness=creator.FitnessMax)


def run(client, seed, evaluations, controller="decoupled", steps=2000, mu=100, lambda_=100, cxpb=0.5, mutpb=0.4,
        progress=print, **model):
    """Returns (history [(evaluations, best)], best genes, best fitness)."""
    rng = random.Random(seed)
    n = controllers.genes(controller)
    toolbox = base.Toolbox()
    toolbox.register("mate", tools.cxTwoPoint)
    toolbox.register("mutate", tools.mutGaussian, mu=0.0, sigma=0.2, indpb=0.1)
    toolbox.register("select", tools.selTournament, tournsize=3)
    random.seed(seed)  # DEAP's operators draw from the random module

    def score(individuals):
        fresh = [ind for ind in individuals if not ind.fitness.valid]
        for ind, f in zip(fresh, client.evaluate(fresh, controller, steps, **model)):
            ind.fitness.values = (f,)
        return len(fresh)

    population = [creator.Individual(rng.uniform(-1, 1) for _ in range(n)) for _ in range(mu)]
    used = score(population)
    hall = tools.HallOfFame(1)
    hall.update(population)
    history = [(used, hall[0].fitness.values[0])]
    while used < evaluations:
        offspring = []
        for _ in range(lambda_):
            op = random.random()
            if op < cxpb:
                a, b = (toolbox.clone(i) for i in random.sample(population, 2))
                child = toolbox.mate(a, b)[0]
            elif op < cxpb + mutpb:
                child = toolbox.mutate(toolbox.clone(random.choice(population)))[0]
            else:
                child = toolbox.clone(random.choice(population))
                offspring.append(child)
                continue
            child[:] = clip(child)
            del child.fitness.values
            offspring.append(child)
        used += score(offspring)
        population = toolbox.select(population + offspring, mu)
        hall.update(population)
        history.append((used, hall[0].fitness.values[0]))
        progress(f"deap ga seed {seed}: {used} evaluations, best {hall[0].fitness.values[0]:.3f}")
    return history, list(hall[0]), hall[0].fitness.values[0]


if __name__ == "__main__":
    main(__doc__, run, "deap ga")
