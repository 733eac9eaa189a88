#!/usr/bin/env bash
# Prints the table of what seeing a run costs (docs/PERFORMANCE.md, "Seeing it"):
#  1. a 5000-step replay file: its size and the time to write it, against the same --eval without it;
#  2. the dashboard's cost to the master: evaluations per second of a run (master + 2 workers)
#     with a dashboard polling every 500 ms and without, interleaved repetitions;
#  3. a Prometheus scrape of /metrics: time and size.
# Every ratio compares figures measured in this one run. BENCH_QUICK=1: fewer repetitions.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
dashboard=$b/dashboard/bipedevo-dashboard
reps=$([ "$quick" = 1 ] && echo 1 || echo 5)
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
seconds() { local s; s=$(date +%s.%N); "$@" >/dev/null 2>&1; echo "$(date +%s.%N) - $s" | bc -l; }

# 1. The replay file of a walker that completes 5000 steps.
genome=$top/data/reproduction/steps5000-noise0.25x3-decoupled-seed1/best.json
plain=() replay=()
for _ in $(seq 1 "$reps"); do
  plain+=("$(seconds "$worker" --eval "$genome" --steps 5000 --evaluation-noise-force 0)")
  replay+=("$(seconds "$worker" --eval "$genome" --steps 5000 --evaluation-noise-force 0 --replay "$tmp/walk.html")")
done
p=$(printf '%s\n' "${plain[@]}" | median) r=$(printf '%s\n' "${replay[@]}" | median)
size=$(stat -c %s "$tmp/walk.html")
echo "| replay (median of $reps) | value | ratio |"
echo "|---|---|---|"
printf '| --eval, 5000 steps, no replay | %.1f ms | 1 |\n' "$(echo "$p * 1000" | bc -l)"
printf '| --eval, 5000 steps, --replay walk.html | %.1f ms | %.2f x |\n' "$(echo "$r * 1000" | bc -l)" "$(echo "$r / $p" | bc -l)"
printf '| replay file size | %.2f MB (%d bytes; viewer script %d bytes) | - |\n' "$(echo "$size / 1000000" | bc -l)" "$size" \
  "$(stat -c %s "$b/viewer/replay.js")"
echo

# 2. The dashboard's cost to the master.
GA=(--population 200 --generations "$([ "$quick" = 1 ] && echo 3 || echo 6)" --seed 1 --fitness-cache false
    --fall-height-fraction 0 --twist-limit-rad 3.14159 --airborne-steps-limit 2000)
run() {  # NAME DASHBOARD(0/1): "evaluations/s over the run's evaluation time, the master's CPU seconds"
  local name=$1 with=$2 ipc="ipc://$tmp/$1.ipc" wp=() dp=""
  rm -rf "$tmp/$name"
  for _ in 1 2; do "$worker" --connect "$ipc" --log-level warn & wp+=($!); pids+=($!); done
  if [ "$with" = 1 ]; then
    "$dashboard" --connect "ipc://$tmp/$name-status.ipc" --http-bind 127.0.0.1:0 --poll-ms 500 --log-level error >/dev/null 2>&1 & dp=$!
    pids+=("$dp")
  fi
  local cpu
  cpu=$( { TIMEFORMAT='%U %S'; time "$master" "${GA[@]}" --log-level warn --bind "$ipc" --min-workers 2 \
    --status-bind "ipc://$tmp/$name-status.ipc" --out "$tmp/$name" >/dev/null 2>&1; } 2>&1 | awk '{print $1 + $2}')
  kill "${wp[@]}" $dp 2>/dev/null; wait "${wp[@]}" $dp 2>/dev/null || true
  awk -F, -v cpu="$cpu" 'NR > 1 {s += $3; n += $2} END {printf "%.2f %.3f %.1f\n", n / s, cpu, s}' "$tmp/$name/timing.csv"
}
without=() with=() cpu0=() cpu1=() span=()
for i in $(seq 1 "$reps"); do
  read -r e c t < <(run "plain$i" 0); without+=("$e"); cpu0+=("$c")
  read -r e c t < <(run "dash$i" 1); with+=("$e"); cpu1+=("$c"); span+=("$t")
done
w0=$(printf '%s\n' "${without[@]}" | median) w1=$(printf '%s\n' "${with[@]}" | median)
c0=$(printf '%s\n' "${cpu0[@]}" | median) c1=$(printf '%s\n' "${cpu1[@]}" | median)
t1=$(printf '%s\n' "${span[@]}" | median)
echo "| the dashboard's cost (master + 2 workers, full-length evaluations, median of $reps) | no dashboard | dashboard polling every 500 ms | ratio |"
echo "|---|---|---|---|"
printf '| evaluations per second | %s | %s | %.4f |\n' "$w0" "$w1" "$(echo "$w1 / $w0" | bc -l)"
printf '| master CPU time (user + system) | %.3f s | %.3f s | %+.3f s |\n' "$c0" "$c1" "$(echo "$c1 - $c0" | bc -l)"
printf '| master CPU per status request answered (about %d requests) | - | %.0f us | %.4f%% of a core at 2 requests/s |\n' \
  "$(echo "$t1 * 2 / 1" | bc)" "$(echo "($c1 - $c0) / ($t1 * 2) * 1000000" | bc -l)" "$(echo "($c1 - $c0) / $t1 * 100" | bc -l)"
echo "each run's evaluations/s without: ${without[*]}; with: ${with[*]}"
echo

# 3. A Prometheus scrape, while a run goes on.
port=$((20000 + RANDOM % 30000))
"$master" --population 200 --generations 50 --seed 2 --local-threads 1 --status-bind "" --metrics-bind "127.0.0.1:$port" \
  --log-level warn --out "$tmp/metrics" >/dev/null 2>&1 &
mp=$!; pids+=("$mp")
for _ in $(seq 1 100); do curl -sf "http://127.0.0.1:$port/metrics" >/dev/null && break; sleep 0.05; done
times=()
for _ in $(seq 1 50); do times+=("$(curl -s -o "$tmp/m.txt" -w '%{time_total}' "http://127.0.0.1:$port/metrics")"); done
kill "$mp"; wait "$mp" 2>/dev/null || true
echo "| /metrics scrape (curl, loopback, median of 50) | value |"
echo "|---|---|"
printf '| scrape time | %.2f ms |\n' "$(printf '%s\n' "${times[@]}" | median | awk '{print $1 * 1000}')"
echo "| page size | $(stat -c %s "$tmp/m.txt") bytes, $(grep -c '^bipedevo_' "$tmp/m.txt") bipedevo_ samples |"
