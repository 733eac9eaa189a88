#!/usr/bin/env bash
# Prints the benchmark table: the simulation's cost against the bare ODE step (Google Benchmark,
# bench/simulation_bench.cpp), and evaluations per second of the real service on this machine
# (in-process threads vs master + N worker processes) over one fixed set of genomes: the 200
# random genomes of generation 0 of seed 1 (the paper's early-ending mix) and the first
# generations after it. Run it on an otherwise idle machine.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/tools/build.sh" >/dev/null
b=$top/build
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo
"$b/bench/bipedevo_bench" --benchmark_format=json --benchmark_out="$tmp/sim.json" >/dev/null 2>&1
/usr/bin/python3 - "$tmp/sim.json" <<'PY'
import json, sys
runs = {r["name"]: r for r in json.load(open(sys.argv[1]))["benchmarks"]}
bare = runs["BM_BareOdeStep"]["cpu_time"] / 1000
walk = runs["BM_StepOverheadAlongAWalk"]
full = runs["BM_Evaluation2000Steps"]["cpu_time"]
print("| figure | value | ratio |")
print("|---|---|---|")
print(f"| bare ODE step (collision + dWorldStep), standing | {bare:.2f} us | - |")
print(f"| bare ODE step along an evolved walk | {walk['bare_step_us']:.2f} us | 1 |")
print(f"| simulation step along the same walk (networks, motors, sensing, checks) | {walk['simulation_step_us']:.2f} us | {walk['ratio']:.3f} x the bare step |")
print(f"| one 2000-step evaluation of that walker | {full:.1f} ms CPU | - |")
PY
echo
GA=(--population 200 --generations 3 --seed 1 --log-level warn)
service() {  # service NAME FLAGS...: seconds spent evaluating, from timing.csv
  local name=$1; shift
  "$@" >/dev/null 2>&1
  awk -F, 'NR > 1 {s += $3; n += $2} END {printf "%s %d %.3f\n", "'"$name"'", n, s}' "$tmp/$name/timing.csv"
}
{
  service local1 "$b/master/bipedevo-master" "${GA[@]}" --local-threads 1 --out "$tmp/local1"
  service local2 "$b/master/bipedevo-master" "${GA[@]}" --local-threads 2 --out "$tmp/local2"
  for workers in 1 2; do
    pids=()
    for _ in $(seq 1 $workers); do
      "$b/worker/bipedevo-worker" --connect "ipc://$tmp/w$workers.ipc" --log-level warn & pids+=($!)
    done
    service "workers$workers" "$b/master/bipedevo-master" "${GA[@]}" --bind "ipc://$tmp/w$workers.ipc" \
      --status-bind "" --out "$tmp/workers$workers"
    kill "${pids[@]}"; wait "${pids[@]}" 2>/dev/null || true
  done
  "$b/worker/bipedevo-worker" --connect "ipc://$tmp/t2.ipc" --threads 2 --log-level warn & pid=$!
  service "threads2" "$b/master/bipedevo-master" "${GA[@]}" --bind "ipc://$tmp/t2.ipc" --status-bind "" \
    --out "$tmp/threads2"
  kill "$pid"; wait "$pid" 2>/dev/null || true
} > "$tmp/service.txt"
for run in local2 workers1 workers2 threads2; do
  cmp -s "$tmp/local1/stats.csv" "$tmp/$run/stats.csv" || echo "warning: $run gave other results than local1"
done
/usr/bin/python3 - "$tmp/service.txt" <<'PY'
import sys
rows = {name: (int(n), float(s)) for name, n, s in (line.split() for line in open(sys.argv[1]))}
base = rows["local1"][0] / rows["local1"][1]
labels = {"local1": "in-process, 1 thread", "local2": "in-process, 2 threads",
          "workers1": "master + 1 worker process", "workers2": "master + 2 worker processes",
          "threads2": "master + 1 worker process with --threads 2"}
print("| evaluator (generations 0-2 of seed 1, early-ending mix) | evaluations | evaluations/s | vs 1 in-process thread |")
print("|---|---|---|---|")
for name in ["local1", "local2", "workers1", "workers2", "threads2"]:
    n, s = rows[name]
    print(f"| {labels[name]} | {n} | {n / s:.0f} | {n / s / base:.2f} |")
PY
