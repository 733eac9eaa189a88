#!/usr/bin/env bash
# One bipedevo run as a Slurm job: the master as one step on the first node, one worker step per
# allocated task. Results and the checkpoint go to BIPEDEVO_OUT (on a shared file system); a job
# that is requeued, or resubmitted after its time limit or a cancellation, resumes from the
# checkpoint. Submit with deploy/slurm/submit.sh, or directly:
#   BIPEDEVO_OUT=/shared/runs/d1 sbatch --ntasks=9 deploy/slurm/bipedevo.sbatch --seed 1
# Arguments are bipedevo-master flags. Environment:
#   BIPEDEVO_OUT       output folder (required; shared between nodes)
#   BIPEDEVO_BIN       folder holding bipedevo-master and bipedevo-worker (default: build tree)
#   BIPEDEVO_PORT      master's worker port (default 5555); the status port is BIPEDEVO_PORT + 1
#   BIPEDEVO_MASTER_ADDR the address workers connect to (default: the first node's address, from
#                      its host name unless that is a loopback address, else its first address)
#   BIPEDEVO_THREADS   evaluation threads per worker step (default: its CPUs, SLURM_CPUS_PER_TASK)
#   BIPEDEVO_CURVE_DIR require CURVE: a folder with master.key, master.pub, worker.key and clients/
#                      holding the admitted public keys (worker.pub at least); see bipedevo-keygen
#SBATCH --job-name=bipedevo
#SBATCH --requeue
#SBATCH --no-kill
#SBATCH --open-mode=append
#SBATCH --signal=B:USR1@60
set -euo pipefail

here=${SLURM_SUBMIT_DIR:-$(pwd)}
top=${BIPEDEVO_TOP:-$here}
bin=${BIPEDEVO_BIN:-$top/build}
out=${BIPEDEVO_OUT:?set BIPEDEVO_OUT to the (shared) output folder}
port=${BIPEDEVO_PORT:-5555}
threads=${BIPEDEVO_THREADS:-${SLURM_CPUS_PER_TASK:-1}}
master_host=$(hostname -s)
master_addr=${BIPEDEVO_MASTER_ADDR:-$( (getent hosts "$master_host" || true) | awk '$1 !~ /^127\./ {print $1; exit}')}
master_addr=${master_addr:-$(hostname -I 2>/dev/null | awk '{print $1}')}
master_addr=${master_addr:-127.0.0.1}
workers=${SLURM_NTASKS:-1}
nodes=${SLURM_JOB_NUM_NODES:-1}

# Every node must see the output folder (the checkpoint lives there): a token written here must
# be visible on each of them.
if [ "$nodes" -gt 1 ]; then
  mkdir -p "$out"
  token="$out/.shared-${SLURM_JOB_ID:-0}"
  : >"$token"
  blind=$(srun --overlap -N "$nodes" --ntasks-per-node=1 bash -c '[ -f "$1" ] || hostname -s' _ "$token" 2>&1) || true
  rm -f "$token"
  if [ -n "$blind" ]; then
    echo "bipedevo job: the output folder $out is not shared with every node: not visible on" $blind >&2
    exit 2
  fi
fi

source "$top/deploy/launch.sh"
# The master shares a CPU with a worker (it is mostly idle); each worker is its own step.
MASTER_PREFIX=(srun --overlap -n1 -N1 -w "$master_host" --kill-on-bad-exit=0)
WORKER_PREFIX=(srun --exact -n1 -N1 --kill-on-bad-exit=0)
WORKER_FLAGS=(--threads "$threads")
curve=()
if [ -n "${BIPEDEVO_CURVE_DIR:-}" ]; then
  curve=(--curve-secret-key "$BIPEDEVO_CURVE_DIR/master.key" --curve-clients "$BIPEDEVO_CURVE_DIR/clients")
  WORKER_FLAGS+=(--curve-server-key "$BIPEDEVO_CURVE_DIR/master.pub" --curve-secret-key "$BIPEDEVO_CURVE_DIR/worker.key")
fi
echo "bipedevo job ${SLURM_JOB_ID:-?} (restart ${SLURM_RESTART_COUNT:-0}): master on $master_host ($master_addr:$port), $workers workers on $nodes nodes"
launch_run "$bin/master/bipedevo-master" "$bin/worker/bipedevo-worker" "$workers" "tcp://$master_addr:$port" \
  "tcp://*:$port" "$out" -- --status-bind "tcp://*:$((port + 1))" ${curve[@]+"${curve[@]}"} "$@"
