#!/usr/bin/env bash
# deploy/slurm against a real single-node Slurm that this test installs, starts and stops: a
# job's results equal a local run with the same seed; a job cancelled mid-run and resubmitted
# ends with the same results.
source "$(dirname "$0")/../e2e/lib.sh"
source "$(dirname "$0")/slurm_lib.sh"
top=$(cd "$(dirname "$0")/../.." && pwd)
[ "$(id -u)" -eq 0 ] || { echo "skipped: needs root to run Slurm"; exit 0; }
started=$(date +%s)
trap 'slurm_stop; cleanup' EXIT
slurm_start || fail "slurm did not start"
pass "single-node Slurm up ($(sinfo -h -o '%N %C'))"

GA=(--population 40 --survivors 20 --crossover-pairs 5 --mutated-copies 10 --steps 2000 --seed 11
    --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000)
timeout 120 "$MASTER" "${GA[@]}" --generations 12 --local-threads 2 --out "$TMP/local" >"$TMP/local.log" 2>&1 \
  || fail "local reference run"

submit() {  # submit OUT PORT [submit options]: prints the job id
  local out=$1 port=$2; shift 2
  timeout 30 bash "$top/deploy/slurm/submit.sh" --out "$out" --workers-per-node 2 --port "$port" "$@" -- "${GA[@]}" \
    --generations 12
}
KEYGEN=$(dirname "$MASTER")/../tools/bipedevo-keygen
mkdir -p "$TMP/keys/clients"
"$KEYGEN" --out "$TMP/keys" --name master >/dev/null && "$KEYGEN" --out "$TMP/keys" --name worker >/dev/null
cp "$TMP/keys/worker.pub" "$TMP/keys/clients/"
port=$((20000 + RANDOM % 20000))
job=$(submit "$TMP/slurm" "$port") || fail "sbatch"
slurm_wait "$job" 120 || { scancel "$job"; fail "job $job did not finish"; }
same_results "$TMP/local" "$TMP/slurm"
pass "Slurm job $job: results identical to the local run"

port=$((port + 2))
job=$(submit "$TMP/cancel" "$port" --curve-dir "$TMP/keys") || fail "sbatch (to cancel)"
wait_for rows_at_least "$TMP/cancel/stats.csv" 4 || fail "no progress in job $job"
scancel "$job"
slurm_wait "$job" 60 || fail "cancelled job $job did not leave the queue"
rows_at_least "$TMP/cancel/stats.csv" 13 && fail "job $job finished before it was cancelled: make the run longer"
job=$(submit "$TMP/cancel" "$port" --curve-dir "$TMP/keys") || fail "resubmission"
slurm_wait "$job" 120 || { scancel "$job"; fail "resubmitted job $job did not finish"; }
grep -q "resuming the run" "$TMP"/cancel/slurm-*.out || fail "the resubmitted job did not resume"
same_results "$TMP/local" "$TMP/cancel"
grep -q "CURVE required" "$TMP"/cancel/slurm-*.out || fail "the CURVE job did not use CURVE"
pass "cancelled mid-run and resubmitted (with CURVE keys): identical results"
echo "slurm test: all passed in $(( $(date +%s) - started )) s"
