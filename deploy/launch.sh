# Shared launch logic for deploy/local (and the cluster launchers): start workers, start the
# master, forward Ctrl-C / SIGTERM to the master (which leaves a resumable checkpoint), reap all.
# Source it, then call `launch_run MASTER WORKER WORKERS ENDPOINT -- MASTER_FLAGS...`.

launch_run() {
  local master=$1 worker=$2 workers=$3 endpoint=$4
  shift 5  # the 4 arguments and "--"
  local worker_pids=() master_pid code
  for _ in $(seq 1 "$workers"); do
    "$worker" --connect "$endpoint" --log-level warn &
    worker_pids+=($!)
  done
  "$master" --bind "$endpoint" "$@" &
  master_pid=$!
  # The master gets the signal and stops at its next poll; the workers go when it is done.
  trap 'kill -INT "$master_pid" 2>/dev/null || true' INT TERM
  set +e
  wait "$master_pid"; code=$?
  while kill -0 "$master_pid" 2>/dev/null; do wait "$master_pid"; code=$?; done
  set -e
  trap - INT TERM
  for pid in "${worker_pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${worker_pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  return "$code"
}
