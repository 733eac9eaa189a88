#!/usr/bin/env bash
# The generation barrier, measured (docs/PERFORMANCE.md, "The barrier, measured"): a master with
# W emulated workers, each a socket of `bipedevo-worker --null-evaluation --sleep-costs` that
# takes its genomes one at a time and answers each after a real evaluation's cost: the costs of
# every evaluation of a recorded run of the paper's protocol (its steps x the microseconds per
# step that run measured on one thread), chosen per genome by its genes, times a time dilation D
# (the same for every row of a W: at least 10, so that a poll's millisecond of lateness is small
# beside a cost, and large enough that the master's load on these 2 cores is what a real
# cluster's would be at 1/D of the speed). Prints, per configuration: evaluations per second
# (in emulated time: x D), worker utilization (the sockets' busy time / (W x the run's wall time
# from the last worker's hello to the end)), the master's CPU per evaluation, the real
# evaluations per second and the real cores one master feeds (real evaluations/s x the cost
# model's mean evaluation). At W = 1000 also rows at D = 4 and D = 1: a real cluster's pace, and
# the D = 4 run with a tenth of the sockets killed and restarted (its results compared with the
# undisturbed run's). Then the all-in cost by socket count at D = 1 (W = 8, 64, 256, 1000; rows
# "allin-", ALLIN_WS=... to choose the W).
# Arguments: the W to run (e.g. `bash bench/barrier.sh 1000`); none: 16 64 256 1000.
# BARRIER_ONLY=REGEX: only the rows whose name matches (e.g. 'islands128').
# BENCH_QUICK=1: W = 16 and 64 only, fewer generations (a smoke run, not for the record).
set -euo pipefail
source "$(dirname "$0")/lib.sh"

# 1. The cost model: a real run of the paper's protocol, one thread, every evaluation's steps.
rec=$tmp/recorded
"$master" --controller decoupled --seed 1 --generations "$([ "$quick" = 1 ] && echo 8 || echo 40)" \
  --local-threads 1 --status-bind "" --log-level warn --out "$rec"
/usr/bin/python3 - "$rec" "$tmp/costs.txt" <<'PY'
import csv, struct, sys
rec, out = sys.argv[1], sys.argv[2]
genes = 60  # decoupled
data = open(f"{rec}/fitness-cache.bin", "rb").read()
magic = b"bipedevo-fitness-cache-1\n"
assert data.startswith(magic), "not a fitness cache"
size = genes + 13
steps = [struct.unpack_from("<i", data, len(magic) + k * size + genes + 8)[0]
         for k in range((len(data) - len(magic)) // size)]
seconds = sum(float(r["eval_seconds"]) for r in csv.DictReader(open(f"{rec}/timing.csv")))
us_per_step = seconds * 1e6 / sum(steps)
with open(out, "w") as f:
    f.write("".join(f"{s * us_per_step:.1f}\n" for s in steps))
print(f"cost model: {len(steps)} evaluations of the paper's protocol (decoupled, seed 1), "
      f"mean {sum(steps) / len(steps):.0f} steps, {us_per_step:.2f} us per step on one thread: "
      f"mean evaluation {sum(steps) * us_per_step / len(steps) / 1000:.2f} ms, longest {max(steps) * us_per_step / 1000:.2f} ms")
PY

# one NAME LABEL W D GA_FLAGS...: a master with W sleeping sockets (in processes of at most 100).
# FAULT=REF NAME...: once island 0 has finished 2 generations, one worker process (a tenth of the
# sockets at W = 1000) is killed (SIGKILL) and started again; the run's results are then compared
# with row REF's, the same run undisturbed.
one() {
  local name=$1 label=$2 w=$3 d=$4; shift 4
  [[ $name =~ ${BARRIER_ONLY:-.} ]] || return 0
  local ipc="ipc://$tmp/$name.ipc" wp=() left=$w
  sockets() {  # sockets N: one worker process of N sockets
    "$worker" --connect "$ipc" --null-evaluation --connections "$1" --sleep-costs "$tmp/costs.txt" \
      --time-dilation "$d" --log-level info >"$tmp/$name.w${#wp[@]}.log" 2>&1 & wp+=($!); pids+=($!)
  }
  while [ "$left" -gt 0 ]; do
    local n=$(( left > 100 ? 100 : left ))
    sockets "$n"
    left=$(( left - n ))
  done
  /usr/bin/time -f "%U %S" -o "$tmp/$name.time" "$master" --allow-null-workers --min-workers "$w" --bind "$ipc" \
    --status-bind "" --log-level info --out "$tmp/$name" "$@" >"$tmp/$name.log" 2>&1 &
  local run=$!; pids+=($run)
  if [ -n "${FAULT:-}" ]; then
    until [ "$(wc -l 2>/dev/null < "$tmp/$name/islands/000/stats.csv" || echo 0)" -ge 3 ] || ! kill -0 "$run"; do
      sleep 0.05
    done
    local victim=${wp[0]} first=$(( w > 100 ? 100 : w ))
    kill -9 "$victim"; wait "$victim" 2>/dev/null || true
    sleep 1
    sockets "$first"
  fi
  wait "$run"
  kill "${wp[@]}" 2>/dev/null || true; wait "${wp[@]}" 2>/dev/null || true
  echo "$name $w $d $label"
  if [ -n "${FAULT:-}" ] && [ -d "$tmp/$FAULT" ]; then
    local verdict="the same stats.csv, best.json and every island's stats.csv and generations/ as $FAULT"
    cmp -s "$tmp/$FAULT/stats.csv" "$tmp/$name/stats.csv" && cmp -s "$tmp/$FAULT/best.json" "$tmp/$name/best.json" || verdict="DIFFERENT from $FAULT"
    for island in "$tmp/$FAULT"/islands/*; do
      local other=$tmp/$name/islands/$(basename "$island")
      cmp -s "$island/stats.csv" "$other/stats.csv" && diff -r "$island/generations" "$other/generations" >/dev/null ||
        verdict="DIFFERENT from $FAULT (island $(basename "$island"))"
    done
    echo "$name: $(grep -c ' lost (' "$tmp/$name.log") worker sockets lost, $(grep -oE '[0-9]+ evaluations re-queued' "$tmp/$name.log" |
      awk '{n += $1} END {print n + 0}') evaluations re-queued; $verdict" >>"$tmp/faults.txt"
  fi
}

# Population P: P/2 new genomes per generation; the rest of the flags in the paper's proportions.
ws=${*:-$([ "$quick" = 1 ] && echo "16 64" || echo "16 64 256 1000")}
gens() { [ "$quick" = 1 ] && echo 3 || echo "$1"; }
# A migration interval M over G generations: M, or 0 when no migration would come within them (the
# master refuses an interval that never migrates; the run is the same without it).
every() { [ "$1" -lt "$2" ] && echo "$1" || echo 0; }
for w in $ws; do
  # D: at least 10 (a poll's millisecond of lateness is then under 2% of a mean evaluation), and
  # at most ~4,000 evaluations per second of real time on these 2 cores.
  d=$(( w <= 240 ? 10 : w / 24 ))
  {
    one "single200-w$w" "one population of 200" "$w" "$d" --population 200 --generations "$(gens 30)"
    one "single2000-w$w" "one population of 2,000" "$w" "$d" --population 2000 --generations "$(gens 6)"
    if [ "$w" -ge 256 ]; then
      one "single20000-w$w" "one population of 20,000" "$w" "$d" --population 20000 --generations 2
    fi
    for k in 4 8 16; do
      one "islands$k-w$w" "$k islands of 200, migration every 10" "$w" "$d" --population 200 --islands "$k" \
        --migration-interval "$(every 10 "$(gens 30)")" --migrants 5 --generations "$(gens 30)"
    done
    if [ "$w" = 1000 ]; then
      for k in 64 128; do
        one "islands$k-w$w" "$k islands of 200, 10 generations (no migration within them)" "$w" "$d" --population 200 \
          --islands "$k" --migration-interval 0 --generations 10
        one "islands${k}g30-w$w" "$k islands of 200, migration every 10, 30 generations" "$w" "$d" --population 200 \
          --islands "$k" --migration-interval 10 --migrants 5 --generations 30
      done
      one "islands128m0-w$w" "128 islands of 200, no migration, 30 generations" "$w" "$d" --population 200 \
        --islands 128 --migration-interval 0 --generations 30
      # At a real cluster's pace: the same run slowed 4 times and not at all (the master's CPU is
      # then what limits), each island checkpointing every generation and by time.
      for dd in 4 1; do
        one "islands128d$dd-w$w" "128 islands of 200, no migration, 6 generations" "$w" "$dd" --population 200 \
          --islands 128 --migration-interval 0 --generations "$(gens 6)"
        one "islands128d${dd}ck60-w$w" "128 islands of 200, no migration, 6 generations, --checkpoint-interval-s 60" \
          "$w" "$dd" --population 200 --islands 128 --migration-interval 0 --generations "$(gens 6)" \
          --checkpoint-interval-s 60
      done
      # Faults at that scale: the D = 4 run again, a tenth of its sockets killed and brought back.
      FAULT=islands128d4-w$w one "islands128d4fault-w$w" "128 islands of 200, no migration, 6 generations, a tenth of the sockets killed and restarted" \
        "$w" 4 --population 200 --islands 128 --migration-interval 0 --generations "$(gens 6)"
      for m in 1 5 30; do
        one "islands16m$m-w$w" "16 islands of 200, migration every $m" "$w" "$d" --population 200 --islands 16 \
          --migration-interval "$(every "$m" 30)" --migrants 5 --generations 30
      done
    fi
  } >>"$tmp/rows.txt"
done

# The all-in cost by socket count, at a real cluster's pace (D = 1: the master's CPU is what
# limits): 128 islands of 200 and one population of 20,000, at W = 8, 64, 256 and 1,000.
for w in $([ "$quick" = 1 ] && echo "8 64" || echo "${ALLIN_WS:-8 64 256 1000}"); do
  {
    one "allin-islands128-w$w" "128 islands of 200, no migration, 6 generations" "$w" 1 --population 200 \
      --islands 128 --migration-interval 0 --generations "$(gens 6)"
    one "allin-single20000-w$w" "one population of 20,000, 2 generations" "$w" 1 --population 20000 --generations 2
  } >>"$tmp/rows.txt"
done

/usr/bin/python3 - "$tmp" <<'PY'
import csv, datetime, glob, re, sys
tmp = sys.argv[1]
def stamp(line):
    return datetime.datetime.strptime(line[1:24], "%Y-%m-%d %H:%M:%S.%f")
costs = [float(line) for line in open(f"{tmp}/costs.txt")]
mean_cost = sum(costs) / len(costs) / 1e6  # seconds of a real core per evaluation
print("| configuration | emulated workers W | dilation D | evaluations | evaluations/s (emulated) | real evaluations/s | "
      "worker utilization | master CPU per evaluation | real cores one master feeds |")
print("|---|---|---|---|---|---|---|---|---|")
for line in open(f"{tmp}/rows.txt"):
    name, w, d, shape = line.rstrip("\n").split(" ", 3)
    w, d = int(w), int(d)
    log = open(f"{tmp}/{name}.log").read().splitlines()
    start = next(stamp(l) for l in log if "workers connected" in l)
    end = next(stamp(l) for l in log if "run finished" in l)
    wall = (end - start).total_seconds()
    busy = sum(float(m) for f in glob.glob(f"{tmp}/{name}.w*.log")
               for m in re.findall(r"busy ([0-9.]+) s of emulated core time", open(f).read()))
    rows = list(csv.DictReader(open(f"{tmp}/{name}/stats.csv")))
    evaluations = sum(int(r["evaluations"]) for r in rows)
    user, system = map(float, open(f"{tmp}/{name}.time").read().split()[-2:])
    real = evaluations / wall
    print(f"| {shape} | {w} | {d} | {evaluations} | {real * d:,.0f} | {real:,.0f} | {busy / (w * wall):.1%} | "
          f"{(user + system) / evaluations * 1e6:.1f} us | {real * mean_cost:,.0f} |")
PY
[ ! -f "$tmp/faults.txt" ] || { echo; cat "$tmp/faults.txt"; }
