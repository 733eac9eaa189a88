#!/usr/bin/env bash
# Prints the benchmark tables (docs/PERFORMANCE.md explains each figure and what limits it):
#  1. the simulation's cost against the bare ODE step (Google Benchmark, bench/simulation_bench.cpp);
#  2. evaluations per second of the real service: in-process threads vs master + N worker
#     processes, over the same fixed genomes, on an early-ending mix (generations 0-2 of the
#     paper's GA, seed 1) and a full-length mix (early stops switched off: every evaluation
#     simulates all 2000 steps);
#  3. the master's dispatch capacity with null-evaluation workers, 1 to 1,000 sockets;
#  4. the master's own cost per generation as the population grows;
#  5. memory per worker process.
# Every ratio compares figures measured in this one run. Run it on an otherwise idle machine.
# BENCH_QUICK=1: smaller workloads (a smoke run, not for the record).
# Arguments: the sections to run (e.g. `bash bench/run.sh 3 4`); none: all five.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
sections=" ${*:-1 2 3 4 5} "
want() { [[ $sections == *" $1 "* ]]; }

# 1. Simulation step vs bare ODE step.
if want 1; then
"$b/bench/bipedevo_bench" --benchmark_format=json --benchmark_out="$tmp/sim.json" --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true >/dev/null 2>&1
/usr/bin/python3 - "$tmp/sim.json" <<'PY'
import json, sys
runs = {r["name"]: r for r in json.load(open(sys.argv[1]))["benchmarks"]}
bare = runs["BM_BareOdeStep_median"]["cpu_time"] / 1000
walk = runs["BM_StepOverheadAlongAWalk_median"]
full = runs["BM_Evaluation2000Steps_median"]["cpu_time"]
print("| simulation (median of 3) | value | ratio |")
print("|---|---|---|")
print(f"| bare ODE step (collision + dWorldStep), standing | {bare:.2f} us | - |")
print(f"| bare ODE step along an evolved walk | {walk['bare_step_us']:.2f} us | 1 |")
print(f"| simulation step along the same walk (networks, motors, sensing, checks) | {walk['simulation_step_us']:.2f} us | {walk['ratio']:.3f} x the bare step |")
print(f"| one 2000-step evaluation of that walker | {full:.1f} ms CPU | - |")
PY
echo
fi

# 2. Evaluations per second: in-process threads vs master + worker processes.
if want 2; then
# service NAME MIX [master flags...]: evaluations and seconds spent evaluating, from timing.csv
service() {
  local name=$1 mix=$2; shift 2
  local ga
  if [ "$mix" = early ]; then
    ga=(--population 200 --generations 3 --seed 1)
  else
    ga=(--population 100 --survivors 50 --crossover-pairs 12 --mutated-copies 26 --generations "$([ "$quick" = 1 ] && echo 2 || echo 4)"
        --seed 1 --fall-height-fraction 0 --twist-limit-rad 3.14159 --airborne-steps-limit 2000)
  fi
  rm -rf "$tmp/$mix-$name"
  "$master" "${ga[@]}" --fitness-cache false --log-level warn --status-bind "" --out "$tmp/$mix-$name" "$@" >/dev/null 2>&1
  awk -F, 'NR > 1 {s += $3; n += $2} END {printf "%s %d %.4f\n", "'"$name"'", n, s}' "$tmp/$mix-$name/timing.csv"
}
# with_workers N WORKER_FLAGS -- NAME MIX: master + N worker processes over ipc
with_workers() {
  local n=$1 wflags=$2 name=$3 mix=$4 ipc="ipc://$tmp/$3-$4.ipc" wp=()
  for _ in $(seq 1 "$n"); do
    # shellcheck disable=SC2086
    "$worker" --connect "$ipc" --log-level warn $wflags & wp+=($!); pids+=($!)
  done
  service "$name" "$mix" --bind "$ipc" --min-workers "$n"
  kill "${wp[@]}"; wait "${wp[@]}" 2>/dev/null || true
}
reps=$([ "$quick" = 1 ] && echo 1 || echo 3)
for mix in early full; do
  for _ in $(seq 1 "$reps"); do  # interleaved repetitions; the table shows each one's median
    service local1 "$mix" --local-threads 1
    service local2 "$mix" --local-threads 2
    with_workers 1 "" workers1 "$mix"
    with_workers 2 "" workers2 "$mix"
    with_workers 1 "--threads 2" threads2 "$mix"
    for run in local2 workers1 workers2 threads2; do
      cmp -s "$tmp/$mix-local1/stats.csv" "$tmp/$mix-$run/stats.csv" || echo "warning: $run gave other results than local1" >&2
    done
  done >"$tmp/service-$mix.txt"
done
/usr/bin/python3 - "$tmp/service-early.txt" "$tmp/service-full.txt" <<'PY'
import sys
labels = {"local1": "in-process, 1 thread", "local2": "in-process, 2 threads",
          "workers1": "master + 1 worker process", "workers2": "master + 2 worker processes",
          "threads2": "master + 1 worker process with --threads 2"}
mixes = []
for path in sys.argv[1:]:
    rates = {}
    for name, n, s in (line.split() for line in open(path)):
        rates.setdefault(name, []).append((int(n), float(s)))
    # the repetition with the median rate
    mixes.append({name: sorted(runs, key=lambda r: r[0] / r[1])[len(runs) // 2] for name, runs in rates.items()})
early, full = mixes
print("| evaluator | early-ending mix: evals/s | vs 1 in-process thread | full-length mix: evals/s | vs 1 in-process thread |")
print("|---|---|---|---|---|")
for name, label in labels.items():
    cells = []
    for mix in (early, full):
        n, s = mix[name]
        base = mix["local1"][0] / mix["local1"][1]
        cells += [f"{n / s:.0f}", f"{n / s / base:.2f}"]
    print(f"| {label} | " + " | ".join(cells) + " |")
e, f = early["local1"][0], full["local1"][0]
print(f"\n(median of {len(open(sys.argv[1]).readlines()) // 5} interleaved repetitions; early-ending mix: the {e} genomes of generations 0-2 of the paper's GA, seed 1; full-length mix: "
      f"{f} genomes, every evaluation 2000 steps; workers over ipc, counted from the first generation after all connected)")
PY
echo

fi

# 3. Dispatch capacity: null-evaluation workers, S sockets spread over P processes.
if want 3; then
pop=$([ "$quick" = 1 ] && echo 4000 || echo 20000)
dispatch() {  # dispatch SOCKETS PROCESSES
  local sockets=$1 processes=$2 ipc="ipc://$tmp/null-$1.ipc" wp=() per=$(( $1 / $2 ))
  for _ in $(seq 1 "$processes"); do
    "$worker" --connect "$ipc" --null-evaluation --connections "$per" --window 32 --log-level warn & wp+=($!); pids+=($!)
  done
  /usr/bin/time -f "%U %S %M" -o "$tmp/null-$sockets.time" "$master" --allow-null-workers --min-workers "$sockets" \
    --bind "$ipc" --status-bind "" --population "$pop" --survivors $((pop / 2)) --crossover-pairs $((pop / 8)) \
    --mutated-copies $((pop / 4)) --generations 6 --out "$tmp/null-$sockets" --log-level warn >/dev/null 2>&1
  local rss=0
  for pid in "${wp[@]}"; do rss=$((rss + $(awk '/VmHWM/ {print $2}' "/proc/$pid/status"))); done
  kill "${wp[@]}"; wait "${wp[@]}" 2>/dev/null || true
  # evaluations and seconds of generations 1-5 (generation 0 also times the first requests)
  # and every generation's evaluations (the whole process's CPU is over all of them)
  awk -F, 'NR > 1 {a += $2} NR > 2 {s += $3; n += $2; c += $6} END {printf "%d %.4f %.4f %d ", n, s, c, a}' \
    "$tmp/null-$sockets/timing.csv"
  echo "$sockets $processes $(cat "$tmp/null-$sockets.time") $rss"
}
{
  dispatch 1 1
  dispatch 8 1
  dispatch 64 2
  dispatch 256 2
  dispatch 1000 2
} >"$tmp/dispatch.txt"
/usr/bin/python3 - "$tmp/dispatch.txt" <<'PY'
import sys
rows = [line.split() for line in open(sys.argv[1])]
dispatch = {r[4]: 1e6 * float(r[2]) / int(r[0]) for r in rows}  # us per evaluation, by socket count
at8 = dispatch.get("8")
print("| null-evaluation worker sockets (processes) | evaluations/s | master CPU per evaluation (dispatch) | dispatch / dispatch at 8 sockets | "
      "all-in master CPU per evaluation | all-in / dispatch at 8 sockets | master's share of a core while dispatching | "
      "master CPU, whole run (s) | master peak RSS | workers' peak RSS, total |")
print("|---|---|---|---|---|---|---|---|---|---|")
for n, s, cpu, every, sockets, processes, user, system, rss, wrss in rows:
    whole = float(user) + float(system)
    allin = 1e6 * whole / int(every)
    ratio = lambda us: f"{us / at8:.2f}x" if at8 else "-"
    print(f"| {sockets} ({processes}) | {int(n) / float(s):,.0f} | {dispatch[sockets]:.2f} us | {ratio(dispatch[sockets])} | "
          f"{allin:.2f} us | {ratio(allin)} | {float(cpu) / float(s):.0%} | {whole:.2f} | "
          f"{int(rss) / 1024:.0f} MiB | {int(wrss) / 1024:.0f} MiB |")
PY
echo "(population $pop: $((pop / 2)) new genomes per generation; rate and dispatch CPU over generations 1-5, the"
echo " master's CPU while dispatching; all-in: the whole process's user + system CPU, files and checkpoints included,"
echo " over every evaluation of the run; window 32 per socket)"
echo

fi

# 4. The master's own cost per generation (null evaluation, 8 sockets in one process).
if want 4; then
pergen() {
  local p=$1 ipc="ipc://$tmp/pg-$1.ipc"
  "$worker" --connect "$ipc" --null-evaluation --connections 8 --window 32 --log-level warn & local wp=$!; pids+=($!)
  "$master" --allow-null-workers --min-workers 8 --bind "$ipc" --status-bind "" --population "$p" \
    --survivors $((p / 2)) --crossover-pairs $((p / 8)) --mutated-copies $((p / 4)) --generations 11 \
    --out "$tmp/pg-$p" --log-level warn >/dev/null 2>&1
  kill "$wp"; wait "$wp" 2>/dev/null || true
  # generations 1-10: breed, evaluate, and the rest of each wall-clock step (stats, files, checkpoint)
  generation_means "$tmp/pg-$p/timing.csv" | {
    read -r n br ev rest
    awk -v p="$p" -v n="$n" -v br="$br" -v ev="$ev" -v rest="$rest" -v ck="$(stat -c %s "$tmp/pg-$p/checkpoint.json")" \
      'BEGIN {printf "| %d | %.2f | %.2f | %.2f | %.2f | %.1f MB |\n", p, br, ev, rest, br + ev + rest, ck / 1e6}'
  }
}
# generation_means TIMING_CSV: generations after the first, and their mean breeding, evaluation and
# rest of the wall-clock step (statistics, files, checkpoint), in ms
generation_means() {
  awk -F, 'NR > 1 {if (NR > 2) {n++; br += $5; ev += $3; rest += ($4 - prev) - $5 - $3} prev = $4}
           END {printf "%d %.6f %.6f %.6f\n", n, 1000 * br / n, 1000 * ev / n, 1000 * rest / n}' "$1"
}
echo "| population | selection + variation (ms) | dispatch, null evaluation (ms) | statistics, files, checkpoint (ms) | whole generation (ms) | checkpoint size |"
echo "|---|---|---|---|---|---|"
for p in 200 2000 $([ "$quick" = 1 ] || echo 20000); do pergen "$p"; done
echo
# The same at the paper's population with real evaluations (2 worker processes): the writer
# thread's files then overlap the next generation's evaluation.
ipc="ipc://$tmp/pg-real.ipc" wp=()
for _ in 1 2; do "$worker" --connect "$ipc" --log-level warn & wp+=($!); pids+=($!); done
"$master" --bind "$ipc" --min-workers 2 --status-bind "" --seed 1 --generations "$([ "$quick" = 1 ] && echo 6 || echo 21)" \
  --out "$tmp/pg-real" --log-level warn >/dev/null 2>&1
kill "${wp[@]}"; wait "${wp[@]}" 2>/dev/null || true
echo "| population 200, real evaluation (2 worker processes) | selection + variation (ms) | evaluation (ms) | statistics, files, checkpoint (ms) |"
echo "|---|---|---|---|"
generation_means "$tmp/pg-real/timing.csv" | { read -r n br ev rest; printf "| generations 1-%d, mean | %.2f | %.1f | %.2f |\n" "$n" "$br" "$ev" "$rest"; }
echo

fi

# 5. Memory per worker process (peak RSS after serving the early-ending mix), and of the master.
if want 5; then
echo "| process | peak RSS |"
echo "|---|---|"
for flags in "--threads 1" "--threads 2" "--null-evaluation --connections 500"; do
  ipc="ipc://$tmp/mem.ipc"
  # shellcheck disable=SC2086
  "$worker" --connect "$ipc" --log-level warn $flags & wp=$!; pids+=($!)
  n=1; [[ $flags == *connections* ]] && n=500
  extra=(); [[ $flags == *null* ]] && extra=(--allow-null-workers)
  "$master" --population 200 --generations 3 --seed 1 --bind "$ipc" --status-bind "" --min-workers "$n" \
    --out "$tmp/mem-$RANDOM" --log-level warn "${extra[@]}" >/dev/null 2>&1
  echo "| bipedevo-worker $flags | $(awk '/VmHWM/ {printf "%.1f MiB", $2 / 1024}' "/proc/$wp/status") |"
  kill "$wp"; wait "$wp" 2>/dev/null || true
done
fi
