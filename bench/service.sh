#!/usr/bin/env bash
# The evaluation service against the GA path, with the same workers (docs/PERFORMANCE.md,
# "The evaluation service"):
#  1. evaluations per second over the same genomes (the paper GA's first generation, seed 1, with
#     early stops off: every evaluation 2000 steps): the GA through the dispatcher vs a Python
#     client sending them in one batch, and in batches of 50 (the GA's new genomes a generation
#     in the paper's proportions at population 100), master + 2 worker processes over ipc;
#  2. the client's overhead: the round trip of a one-genome one-step batch, and the per-genome
#     cost of the whole path (Python encoding, the master, null-evaluation workers) in one batch.
# Every ratio compares figures measured in this one run. Run it on an otherwise idle machine.
# BENCH_QUICK=1: smaller workloads (a smoke run, not for the record).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
py=$b/venv/bin/python  # the Python package of this build
client=$top/bench/service_client.py
population=$([ "$quick" = 1 ] && echo 100 || echo 400)
reps=$([ "$quick" = 1 ] && echo 1 || echo 3)

workers() {  # workers ENDPOINT N [flags]: N worker processes
  local endpoint=$1 count=$2; shift 2
  for _ in $(seq 1 "$count"); do "$worker" --connect "$endpoint" --log-level warn "$@" & pids+=($!); done
}
stop_all() { kill "${pids[@]}" 2>/dev/null || true; wait "${pids[@]}" 2>/dev/null || true; pids=(); }

ga_rate() {  # the GA's first generation (one batch of $population), from timing.csv
  rm -rf "$tmp/ga"
  workers "ipc://$tmp/ga.ipc" 2
  "$master" --population "$population" --generations 1 --seed 1 --fall-height-fraction 0 --twist-limit-rad 3.14159 \
    --airborne-steps-limit 2000 --fitness-cache false --bind "ipc://$tmp/ga.ipc" --min-workers 2 --status-bind "" \
    --log-level warn --out "$tmp/ga" >/dev/null 2>&1
  stop_all
  awk -F, 'NR == 2 {printf "%.2f\n", $2 / $3}' "$tmp/ga/timing.csv"
}
service() {  # service [master flags] -- CLIENT ARGS: a master --serve with 2 workers, one client run
  local flags=()
  while [ "$1" != -- ]; do flags+=("$1"); shift; done; shift
  "$master" --serve --fitness-cache false --bind "ipc://$tmp/s.ipc" --client-bind "ipc://$tmp/c.ipc" --status-bind "" \
    --log-level warn "${flags[@]}" >/dev/null 2>&1 & pids+=($!)
  workers "ipc://$tmp/s.ipc" 2 "${wflags[@]}"
  sleep 0.5
  "$py" "$client" "ipc://$tmp/c.ipc" "$@" | awk '{print $2}'
  stop_all
}

ga=(); one=(); fifty=()
for _ in $(seq 1 "$reps"); do  # interleaved repetitions; the table shows the medians
  ga+=("$(ga_rate)")
  wflags=(); one+=("$(service -- same "$tmp/ga/checkpoint.json" "$population")")
  wflags=(); fifty+=("$(service -- same "$tmp/ga/checkpoint.json" 50)")
done
wflags=(); roundtrip=$(service -- roundtrip 200)
wflags=(--null-evaluation --window 32); bulk=$(service --allow-null-workers -- bulk 20000)
"$py" - "${ga[*]}" "${one[*]}" "${fifty[*]}" "$roundtrip" "$bulk" "$population" <<'PY'
import statistics, sys
ga, one, fifty = (statistics.median(map(float, a.split())) for a in sys.argv[1:4])
n = sys.argv[6]
print("| path (master + 2 worker processes, ipc) | evaluations/s | vs the GA path |")
print("|---|---|---|")
print(f"| the paper's GA (bipedevo-master), one generation of {n} | {ga:.1f} | 1 |")
print(f"| evaluation service, Python client, one batch of {n} | {one:.1f} | {one / ga:.3f} |")
print(f"| evaluation service, Python client, batches of 50 | {fifty:.1f} | {fifty / ga:.3f} |")
print(f"\n(the same {n} genomes each time: the GA's first generation, seed 1, early stops off so that every "
      f"evaluation runs 2000 steps; the GA's figure is its evaluate() time, the client's its wall time; median of "
      f"{len(sys.argv[1].split())} interleaved repetitions)\n")
print("| client overhead | value |")
print("|---|---|")
print(f"| round trip of a one-genome, one-step batch (median of 200) | {float(sys.argv[4]):.2f} ms |")
print(f"| whole path per genome, one batch of 20,000 (null-evaluation workers) | {float(sys.argv[5]):.1f} us |")
PY
