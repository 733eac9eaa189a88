import random, sys
from bipedevo.client import Client
best = [random.uniform(-1, 1) for _ in range(60)]            # a decoupled genome: 60 genes in [-1, 1]
with Client(sys.argv[1] if len(sys.argv) > 1 else "tcp://127.0.0.1:5557") as client:
    best_fitness = client.evaluate([best])[0]
    for generation in range(50):                             # a (1 + 20) evolution strategy
        kids = [[min(1, max(-1, g + random.gauss(0, 0.1))) for g in best] for _ in range(20)]
        for kid, fitness in zip(kids, client.evaluate(kids, controller="decoupled", steps=2000)):
            if fitness > best_fitness: best, best_fitness = kid, fitness
print(f"best fitness {best_fitness:.3f} after {client.evaluations} evaluations")
