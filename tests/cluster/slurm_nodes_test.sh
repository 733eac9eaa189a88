#!/usr/bin/env bash
# deploy/slurm on a real 3-node Slurm (tests/cluster/slurm_nodes_lib.sh: each slurmd in its own
# network and UTS namespace on a bridge, a login namespace for the client commands):
#  1. a job that spans the 3 nodes (master on the first, a worker on each), queried with
#     bipedevo-status from the login node: results identical to a local run;
#  2. a worker node killed mid-run (its slurmd, job steps and their children): the run completes,
#     identical;
#  3. the master's node killed mid-run: Slurm requeues the job, which resumes from the
#     checkpoint when the node is back: identical;
#  4. bad input: more workers than CPUs, the port in use on the first node, a node that cannot
#     reach the master, an output folder one node does not see: each named, none hangs;
#  5. the experiment as one submission;
#  6. a run of islands across the 3 nodes, a worker node killed mid-run: identical to a local one.
# Recovery times are printed. Only addresses inside the namespaces it creates are used.
source "$(dirname "$0")/../e2e/lib.sh"
source "$(dirname "$0")/slurm_lib.sh"
source "$(dirname "$0")/slurm_nodes_lib.sh"
top=$(cd "$(dirname "$0")/../.." && pwd)
[ "$(id -u)" -eq 0 ] || { echo "skipped: needs root for Slurm and network namespaces"; exit 0; }
command -v nft >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nftables >/dev/null
started=$(date +%s)
trap 'cluster_down; cleanup' EXIT
cluster_up 3 2 || fail "the 3-node cluster did not start"
pass "3-node Slurm up in $(( $(date +%s) - started )) s: $(in_login sinfo -h -N -o '%N(%C)' | tr '\n' ' ')"

GA=(--population 40 --survivors 20 --crossover-pairs 5 --mutated-copies 10 --steps 2000 --seed 13
    --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 --generations 40)
timeout 300 "$MASTER" "${GA[@]}" --local-threads 2 --out "$TMP/local" >"$TMP/local.log" 2>&1 || fail "local reference run"

submit() {  # submit OUT PORT [submit options]: prints the job id (from the login node)
  local out=$1 port=$2; shift 2
  in_login timeout 30 bash "$top/deploy/slurm/submit.sh" --out "$out" --nodes 3 --workers-per-node 1 --port "$port" \
    "$@" -- "${GA[@]}"
}
master_node() {  # master_node OUT: the node number the job's master runs on
  local host
  host=$(grep -ho "master on [a-z0-9]*" "$1"/slurm-*.out | tail -1 | awk '{print $3}')
  echo "${host##*n}"
}
job_story() {  # job_story JOB OUT: what Slurm and the job said, for a failure message (never fails)
  echo "its output: $(tail -n 12 "$2"/slurm-*.out 2>&1); job completion: $(grep "JobId=$1 " "$CLUSTER_DIR/log/jobcomp.txt" 2>&1 || true); slurmctld: $(grep "JobId=$1\b" "$CLUSTER_DIR/log/slurmctld.log" 2>&1 | tail -n 12 || true)"
}
joined() {  # joined OUT NODE: the master logged NODE's worker joining (a worker may start after the first rows)
  grep -q "worker $(node_name "$2"):[0-9]*:[0-9]* joined" "$1"/slurm-*.out
}
stamp() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.1f", b - a}'; }

# 1. A job across the 3 nodes.
port=$((20000 + RANDOM % 20000))
job=$(submit "$TMP/span" "$port") || fail "sbatch"
wait_for rows_at_least "$TMP/span/stats.csv" 3 || fail "no progress in job $job"
for n in 1 2 3; do wait_for joined "$TMP/span" "$n" || fail "no worker joined from $(node_name "$n")"; done
m=$(master_node "$TMP/span")
json=$(in_login "$STATUS" --connect "tcp://$(node_addr "$m"):$((port + 1))" --json) || fail "bipedevo-status from the login node"
echo "$json" | grep -q '"workers_connected":3' || fail "not 3 workers: $json"
cluster_wait "$job" 300 || { in_login scancel "$job"; fail "job $job did not finish"; }
same_results "$TMP/local" "$TMP/span"
pass "job $job spanned the 3 nodes (master on $(node_name "$m"), status read from the login node: 3 workers): results identical to the local run"

# 2. A worker node killed mid-run.
port=$((port + 2))
job=$(submit "$TMP/worker-lost" "$port") || fail "sbatch"
wait_for rows_at_least "$TMP/worker-lost/stats.csv" 4 || fail "no progress in job $job"
m=$(master_node "$TMP/worker-lost")
victim=$(( m % 3 + 1 ))
wait_for joined "$TMP/worker-lost" "$victim" || fail "no worker joined from $(node_name "$victim")"
killed=$(stamp)
node_kill "$victim"
wait_for grep -q "$(node_name "$victim"):.* lost" "$TMP/worker-lost"/slurm-*.out || fail "the master did not notice"
noticed=$(stamp)
cluster_wait "$job" 300 || { in_login scancel "$job"; fail "job $job did not finish after losing a worker node"; }
finished=$(stamp)
rows_at_least "$TMP/worker-lost/stats.csv" 41 || fail "job $job ended early"
same_results "$TMP/local" "$TMP/worker-lost"
node_start "$victim"
pass "worker node $(node_name "$victim") killed mid-run (slurmd, steps and all): the master re-sent its leases $(elapsed "$killed" "$noticed") s after the kill; job $job completed identically $(elapsed "$killed" "$finished") s after it"

# 3. The master's node killed mid-run. With --no-kill (so that a worker node's loss does not end
#    the job) Slurm keeps the job but loses its batch step; the documented procedure (README, "On
#    a cluster") requeues it: scontrol requeue, and StartTime=now to skip Slurm's requeue delay.
#    It starts again when the node is back and resumes from the checkpoint.
port=$((port + 2))
job=$(submit "$TMP/master-lost" "$port") || fail "sbatch"
wait_for rows_at_least "$TMP/master-lost/stats.csv" 6 || fail "no progress in job $job"
m=$(master_node "$TMP/master-lost")
killed=$(stamp)
node_kill "$m"
done_before=$(( $(wc -l < "$TMP/master-lost/stats.csv") - 1 ))
for _ in $(seq 1 300); do
  case $(node_state "$m") in down*) break ;; esac
  sleep 0.2
done
case $(node_state "$m") in down*) ;; *) fail "slurmctld never took $(node_name "$m") for down: $(node_state "$m")" ;; esac
down=$(stamp)
in_login scontrol requeue "$job" || fail "scontrol requeue $job"
in_login scontrol update JobId="$job" StartTime=now || fail "scontrol update $job StartTime=now"
node_start "$m"
# The requeued job starts at a scheduling pass after its node is back, which may be the main
# loop's periodic one (once a minute by default): wait up to 3 minutes.
resumed_in_time() {
  for _ in 1 2 3; do wait_for grep -q "resuming the run" "$TMP/master-lost"/slurm-*.out && return 0; done
  return 1
}
resumed_in_time || fail "job $job was not requeued and resumed: $(in_login squeue -h -j "$job" -o '%T %r' 2>&1); its output: $(tail -n 4 "$TMP/master-lost"/slurm-*.out); slurmctld: $(grep "JobId=$job\b" "$CLUSTER_DIR/log/slurmctld.log" | tail -n 8)"
resumed=$(stamp)
cluster_wait "$job" 300 || { in_login scancel "$job"; fail "requeued job $job did not finish"; }
finished=$(stamp)
grep -q "restart 1" "$TMP/master-lost"/slurm-*.out || fail "job $job did not restart as a requeue"
# A requeued job that Slurm ends before its run is done (seen once in CI, with no output kept) is
# resubmitted (docs/CLUSTER.md: a resubmitted job with the same --out resumes). An
# error of the master's own is a failure.
if ! rows_at_least "$TMP/master-lost/stats.csv" 41; then
  why=$(job_story "$job" "$TMP/master-lost")
  sed -n '/(restart 1)/,$p' "$TMP/master-lost"/slurm-*.out | grep -E '^bipedevo-master: |\[master\] \[(error|critical)\]' \
    && fail "requeued job $job: the master failed; $why"
  echo "note: requeued job $job ended after $(( $(wc -l < "$TMP/master-lost/stats.csv") - 1 )) generations; resubmitted (docs/CLUSTER.md). $why"
  job=$(submit "$TMP/master-lost" "$port") || fail "sbatch (resubmission)"
  cluster_wait "$job" 300 || { in_login scancel "$job"; fail "resubmitted job $job did not finish"; }
  rows_at_least "$TMP/master-lost/stats.csv" 41 || fail "resubmitted job $job ended early too: $(job_story "$job" "$TMP/master-lost")"
fi
same_results "$TMP/local" "$TMP/master-lost"
pass "the master's node $(node_name "$m") killed after $done_before generations: down in Slurm $(elapsed "$killed" "$down") s later (SlurmdTimeout 10 s); requeued, node back, job $job resuming $(elapsed "$killed" "$resumed") s after the kill, finished identically $(elapsed "$killed" "$finished") s after it"

# 4. Bad input: each named, none hangs.
node_wait_idle "$m" || fail "$(node_name "$m") did not come back"
out=$(in_login timeout 30 bash "$top/deploy/slurm/submit.sh" --out "$TMP/big" --nodes 3 --workers-per-node 3 \
  -- "${GA[@]}" 2>&1) && fail "3 workers per 2-CPU node were accepted"
echo "$out" | grep -q "3 workers x 1 threads per node need 3 CPUs per node; the nodes here have at most 2" \
  || fail "more workers than CPUs: $out"
busy=$((port + 10))
on_node 1 /usr/bin/python3 -c "import socket, time; s = socket.socket(); s.bind(('0.0.0.0', $busy)); s.listen(); time.sleep(120)" &
PIDS+=($!); squatter=$!
wait_for on_node 1 bash -c "exec 3<>/dev/tcp/$(node_addr 1)/$busy" || fail "the squatter did not listen"
job=$(submit "$TMP/busy" "$busy") || fail "sbatch"
cluster_wait "$job" 60 || { in_login scancel "$job"; fail "job $job hung with its port in use"; }
grep -q "cannot bind worker endpoint tcp://\*:$busy: Address already in use" "$TMP/busy"/slurm-*.out \
  || fail "port in use not named: $(tail -3 "$TMP/busy"/slurm-*.out)"
kill "$squatter"
mkdir -p "$TMP/private"
node_kill 3; node_start 3 "$TMP/private"; node_wait_idle 3 || fail "node 3 did not come back with its private folder"
job=$(submit "$TMP/private/run" "$((port + 12))") || fail "sbatch"
cluster_wait "$job" 60 || { in_login scancel "$job"; fail "job $job hung with an unshared output folder"; }
grep -q "the output folder $TMP/private/run is not shared with every node: not visible on $(node_name 3)" \
  "$TMP/private/run"/slurm-*.out || fail "unshared folder not named: $(cat "$TMP/private/run"/slurm-*.out)"
node_kill 3; node_start 3; node_wait_idle 3 || fail "node 3 did not come back"
port=$((port + 14))
on_node 3 nft -f - <<NFT
table inet bdvcut {
  chain output { type filter hook output priority 0; ip daddr $CLUSTER_NET.0/24 tcp dport $port drop; }
}
NFT
# A run long enough (300 generations, ~30 s) for the cut-off worker's 5 s heartbeat timeout.
LONG=(--generations 300)
timeout 300 "$MASTER" "${GA[@]}" "${LONG[@]}" --local-threads 2 --out "$TMP/local-long" >/dev/null 2>&1 \
  || fail "local 300-generation run"
job=$(in_login timeout 30 bash "$top/deploy/slurm/submit.sh" --out "$TMP/cut" --nodes 3 --workers-per-node 1 \
  --port "$port" -- "${GA[@]}" "${LONG[@]}") || fail "sbatch"
cluster_wait "$job" 300 || { in_login scancel "$job"; fail "job $job did not finish with a node cut off"; }
on_node 3 nft delete table inet bdvcut
grep -q "no answer from a master at tcp://[0-9.]*:$port yet: is it running, and can this host reach that address" \
  "$TMP/cut"/slurm-*.out || fail "the cut-off node did not say so"
same_results "$TMP/local-long" "$TMP/cut"
pass "bad input named: more workers than CPUs (by submit.sh), the port in use on the first node, an output folder node 3 does not see (jobs ended at once); a node that cannot reach the master says so, the run completes identically without it"

# 5. The paper's experiment (a short version) as one submission: 2 controllers x 2 seeds, each run
#    a job, the report a job after them all. One run cancelled mid-run; the same command again
#    resumes it, keeps the finished ones and replaces the report job.
EXP=(--runs 2 --controllers decoupled,global --out "$TMP/exp/runs" --docs "$TMP/exp/docs" --report "$TMP/exp/REPRODUCTION.md"
     --reeval-steps 600 --slurm --nodes 1 --workers-per-node 2 --threads 1 --port $((port + 20)) --
     --population 20 --survivors 10 --crossover-pairs 3 --mutated-copies 4 --generations 40 --steps 300)
exp_started=$(date +%s)
in_login "$top/build/venv/bin/bipedevo" experiment "${EXP[@]}" >"$TMP/exp1.log" 2>&1 || { cat "$TMP/exp1.log"; fail "experiment.py --slurm"; }
victim_job=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['runs']['global-seed2'])" "$TMP/exp/runs/slurm-jobs.json")
first_report=$(tail -1 "$TMP/exp1.log")
# Its job may queue behind the other three on a loaded machine: up to 3 minutes (3 x wait_for's 60 s).
progressed=false
for _ in 1 2 3; do wait_for rows_at_least "$TMP/exp/runs/global-seed2/stats.csv" 4 && { progressed=true; break; }; done
$progressed || fail "global seed 2 made no progress in 3 minutes: $(in_login squeue 2>&1 | tail -5)"
in_login scancel "$victim_job"
cluster_wait "$victim_job" 60 || fail "cancelled run job $victim_job stayed"
rows_at_least "$TMP/exp/runs/global-seed2/stats.csv" 41 && fail "global seed 2 finished before it was cancelled"
for name in decoupled-seed1 decoupled-seed2 global-seed1; do
  wait_for test -f "$TMP/exp/runs/$name/best.json" || fail "$name did not finish"
done
in_login "$top/build/venv/bin/bipedevo" experiment "${EXP[@]}" >"$TMP/exp2.log" 2>&1 || { cat "$TMP/exp2.log"; fail "experiment.py --slurm again"; }
[ "$(grep -c "done already" "$TMP/exp2.log")" -eq 3 ] || fail "finished runs resubmitted: $(cat "$TMP/exp2.log")"
grep -q "global-seed2: job [0-9]* (resumes its checkpoint)" "$TMP/exp2.log" || fail "the cancelled run was not resubmitted"
grep -q "cancelled the previous report job $first_report" "$TMP/exp2.log" || fail "the stale report job stayed"
report_job=$(tail -1 "$TMP/exp2.log")
cluster_wait "$report_job" 600 || { in_login scancel "$report_job"; fail "report job $report_job did not finish"; }
[ -s "$TMP/exp/REPRODUCTION.md" ] || fail "no report: $(tail -5 "$TMP/exp/runs"/report-*.out)"
[ "$(grep -cE '^\| (decoupled|global) \| \[' "$TMP/exp/REPRODUCTION.md")" -eq 4 ] || fail "the report should list 4 runs"
grep -q "resuming the run" "$TMP/exp/runs/global-seed2"/slurm-*.out || fail "global seed 2 did not resume"
timeout 300 "$MASTER" --controller global --seed 2 --population 20 --survivors 10 --crossover-pairs 3 --mutated-copies 4 \
  --generations 40 --steps 300 --local-threads 2 --out "$TMP/exp-local" >/dev/null 2>&1 || fail "local global seed 2"
same_results "$TMP/exp-local" "$TMP/exp/runs/global-seed2"
pass "the experiment as one submission (4 run jobs + a report job afterok), one run cancelled and the command run again: 3 kept, 1 resumed (identical to an uninterrupted run), report made, in $(( $(date +%s) - exp_started )) s"

# 6. A run of islands across the 3 nodes, a worker node killed mid-run: the same files as a local
#    run of the same islands.
IGA=(--population 40 --survivors 20 --crossover-pairs 5 --mutated-copies 10 --steps 2000 --seed 13
     --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000 --generations 16 --islands 3 --migration-interval 4
     --migrants 3)
timeout 300 "$MASTER" "${IGA[@]}" --local-threads 2 --out "$TMP/islands-local" >"$TMP/islands-local.log" 2>&1 ||
  fail "local run of islands"
port=$((port + 40))
job=$(in_login timeout 30 bash "$top/deploy/slurm/submit.sh" --out "$TMP/islands-lost" --nodes 3 --workers-per-node 1 \
  --port "$port" -- "${IGA[@]}") || fail "sbatch islands"
wait_for rows_at_least "$TMP/islands-lost/stats.csv" 4 || fail "no progress in islands job $job"
m=$(master_node "$TMP/islands-lost")
victim=$(( m % 3 + 1 ))
wait_for joined "$TMP/islands-lost" "$victim" || fail "no worker joined from $(node_name "$victim")"
node_kill "$victim"
wait_for grep -q "$(node_name "$victim"):.* lost" "$TMP/islands-lost"/slurm-*.out || fail "the master did not notice"
cluster_wait "$job" 300 || { in_login scancel "$job"; fail "islands job $job did not finish after losing a worker node"; }
node_start "$victim"
same_islands "$TMP/islands-local" "$TMP/islands-lost"
pass "3 islands across the 3 nodes, worker node $(node_name "$victim") killed mid-run: job $job completed, every file identical to the local run of islands"

echo "slurm nodes test: all passed in $(( $(date +%s) - started )) s"
