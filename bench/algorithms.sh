#!/usr/bin/env bash
# The master's cost per evaluation of each search (--algorithm), whole process (breeding or
# sampling, dispatch, files, checkpoints), with null-evaluation workers (8 sockets in one
# process), so that nothing but the master's own work is counted; and, beside CMA-ES in C++, the
# cost of DEAP's cma.Strategy (generate + update, no evaluation) per sample in Python, the
# strategy docs/ALGORITHMS.md ran through the service. Every figure from this one run. (MAP-Elites
# is not here: its genomes need gait descriptors, which null-evaluation workers do not compute,
# and the master refuses their results.)
#   bash bench/algorithms.sh        (BENCH_QUICK=1: a smoke run, a tenth of the evaluations)
set -euo pipefail
source "$(dirname "$0")/lib.sh"
evaluations=$([ "$quick" = 1 ] && echo 2000 || echo 20000)
run() {  # run NAME FLAGS...: evaluations, user + system CPU seconds and peak RSS of one master
  local name=$1; shift
  local ipc="ipc://$tmp/$name.ipc"
  "$worker" --connect "$ipc" --null-evaluation --connections 8 --window 32 --log-level warn & local wp=$!; pids+=($!)
  /usr/bin/time -f "%U %S %M" -o "$tmp/$name.time" "$master" --allow-null-workers --min-workers 8 --bind "$ipc" \
    --status-bind "" --seed 1 --out "$tmp/$name" --log-level warn "$@" >/dev/null 2>&1
  kill "$wp"; wait "$wp" 2>/dev/null || true
  echo "$name $(cat "$tmp/$name.time")"
}
{
  run ga --population 200 --generations $((evaluations / 100)) --fitness-cache false
  run cmaes-16 --algorithm cmaes --cmaes-evaluations "$evaluations" --cmaes-tolfun 0
  run cmaes-200 --algorithm cmaes --cmaes-lambda 200 --cmaes-evaluations "$evaluations" --cmaes-tolfun 0
} > "$tmp/runs.txt"
/usr/bin/python3 - "$tmp" "$evaluations" <<'PY'
import csv, os, sys, timeit
tmp, budget = sys.argv[1], int(sys.argv[2])
def evaluations(name):
    folder = os.path.join(tmp, name)
    return sum(int(r["evaluations"]) for r in csv.DictReader(open(os.path.join(folder, "stats.csv"))))
rows = []
for line in open(os.path.join(tmp, "runs.txt")):
    name, user, system, rss = line.split()
    n = evaluations(name)
    rows.append((name, n, float(user) + float(system), int(rss)))
import numpy
from deap import base, cma, creator
numpy.random.seed(1)
creator.create("FitnessMax", base.Fitness, weights=(1.0,))
creator.create("Individual", list, fitness=creator.FitnessMax)
strategy = cma.Strategy(centroid=[0.0] * 60, sigma=0.3)
def generation():
    population = strategy.generate(creator.Individual)
    for i, individual in enumerate(population):
        individual.fitness.values = (-sum(x * x for x in individual),)
    strategy.update(population)
generations = 200
deap_seconds = min(timeit.repeat(generation, number=generations, repeat=3))
deap_per_sample = deap_seconds / (generations * strategy.lambda_)
ga_cost = rows[0][2] / rows[0][1]
print("| search (null-evaluation workers, 8 sockets) | evaluations | master CPU, whole run (s) | per evaluation (us) | ratio to the GA | master peak RSS |")
print("|---|---|---|---|---|---|")
labels = {"ga": "paper's GA, population 200",
          "cmaes-16": "CMA-ES, lambda 16 (the default for 60 genes)", "cmaes-200": "CMA-ES, lambda 200"}
for name, n, cpu, rss in rows:
    print(f"| {labels[name]} | {n} | {cpu:.2f} | {1e6 * cpu / n:.1f} | {cpu / n / ga_cost:.2f} | {rss / 1024:.0f} MB |")
print(f"| DEAP cma.Strategy, lambda {strategy.lambda_}: generate + update alone, in Python (no evaluation, no dispatch) | "
      f"{generations * strategy.lambda_} | {deap_seconds:.2f} | {1e6 * deap_per_sample:.1f} | {deap_per_sample / ga_cost:.2f} | - |")
PY
