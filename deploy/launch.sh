# Launch logic shared by deploy/local/run.sh and deploy/slurm/bipedevo.sbatch: start the workers,
# start the master (resuming when the output folder holds a checkpoint, or a run of islands'
# folders), forward Ctrl-C /
# SIGTERM / SIGUSR1 to the master (it stops at once and leaves a resumable checkpoint), reap all.
#
# Source it, then:
#   launch_run MASTER WORKER WORKERS CONNECT_ENDPOINT BIND_ENDPOINT OUT -- MASTER_FLAGS...
# Set the arrays MASTER_PREFIX / WORKER_PREFIX to start the processes through a launcher
# (e.g. MASTER_PREFIX=(srun --overlap -n1)); WORKER_FLAGS=(...) are added to every worker.

MASTER_PREFIX=(${MASTER_PREFIX[@]+"${MASTER_PREFIX[@]}"})
WORKER_PREFIX=(${WORKER_PREFIX[@]+"${WORKER_PREFIX[@]}"})
WORKER_FLAGS=(${WORKER_FLAGS[@]+"${WORKER_FLAGS[@]}"})

launch_run() {
  local master=$1 worker=$2 workers=$3 connect=$4 bind=$5 out=$6
  shift 7  # the 6 arguments and "--"
  local worker_pids=() master_pid code flags=("$@")
  mkdir -p "$out"
  if [ -f "$out/checkpoint.json" ] || [ -d "$out/islands" ]; then
    echo "launch: resuming the run in $out"
    flags=(--resume "$out" "$@")
  else
    flags=(--out "$out" "$@")
  fi
  for _ in $(seq 1 "$workers"); do
    "${WORKER_PREFIX[@]}" "$worker" --connect "$connect" --log-level warn "${WORKER_FLAGS[@]}" &
    worker_pids+=($!)
  done
  "${MASTER_PREFIX[@]}" "$master" --bind "$bind" "${flags[@]}" &
  master_pid=$!
  trap 'kill -TERM "$master_pid" 2>/dev/null || true' INT TERM USR1
  set +e
  wait "$master_pid"; code=$?
  while kill -0 "$master_pid" 2>/dev/null; do wait "$master_pid"; code=$?; done
  set -e
  trap - INT TERM USR1
  for pid in "${worker_pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${worker_pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  return "$code"
}
