# A multi-node Slurm on one machine, for tests: one slurmctld and N slurmd, each slurmd in its own
# network namespace and its own UTS namespace (its own hostname), the namespaces joined by a
# bridge that lives in a namespace of its own; addresses exist only inside them (10.232.0.0/24).
# A "login" namespace on the same bridge runs the client commands (sbatch, squeue, bipedevo-status).
# munge is shared (its socket is a file). Everything lives under $CLUSTER_DIR and is removed by
# cluster_down, which stops only the processes this started (by pid file, and whatever runs in the
# namespaces it created). Root only; source it after tests/cluster/slurm_lib.sh (slurm_install, munge_start).
#
#   cluster_up NODES CPUS   start the cluster (nodes PREFIXn1..n<NODES>, CPUS each)
#   in_login CMD...         run a command on the login node (SLURM_CONF set)
#   on_node N CMD...        run a command in node N's network namespace
#   node_kill N             SIGKILL everything in node N (its slurmd, job steps, their children)
#   node_start N [DIR]      start node N's slurmd again (with DIR: a private, empty DIR there)
#   node_wait_idle N        until node N is idle
#   cluster_down

CLUSTER_PREFIX=${CLUSTER_PREFIX:-bs$$}
CLUSTER_NET=10.232.0
CLUSTER_NODES=0

_ns() { echo "$CLUSTER_PREFIX-$1"; }
node_name() { echo "${CLUSTER_PREFIX}n$1"; }
node_addr() { echo "$CLUSTER_NET.$((10 + $1))"; }
LOGIN_ADDR=$CLUSTER_NET.253
CTL_ADDR=$CLUSTER_NET.254

_attach() {  # _attach NS ADDRESS: a veth from the bridge into NS, with ADDRESS
  local ns=$1 address=$2 port="v${1##*-}"
  ip netns add "$ns"
  ip -n "$ns" link set lo up
  ip -n "$(_ns br)" link add "$port" type veth peer name eth0 netns "$ns"
  ip -n "$(_ns br)" link set "$port" master br0 up
  ip -n "$ns" addr add "$address/24" dev eth0
  ip -n "$ns" link set eth0 up
}

_slurmd() {  # _slurmd N [DIR]: node N's slurmd, in its namespaces, daemonized; with DIR, the node
             # has a mount namespace of its own where DIR is an empty tmpfs (it does not see the
             # files there that the other nodes see)
  local name; name=$(node_name "$1")
  if [ -n "${2:-}" ]; then
    nsenter --net="/var/run/netns/$(_ns "n$1")" unshare --uts --mount --propagation private \
      sh -c "mount -t tmpfs tmpfs $2 && hostname $name && exec /usr/sbin/slurmd -f $CLUSTER_DIR/slurm.conf -N $name"
  else
    nsenter --net="/var/run/netns/$(_ns "n$1")" unshare --uts \
      sh -c "hostname $name && exec /usr/sbin/slurmd -f $CLUSTER_DIR/slurm.conf -N $name"
  fi
}

cluster_up() {
  local nodes=$1 cpus=$2 host node_lines="" names=()
  CLUSTER_NODES=$nodes
  CLUSTER_DIR=$(mktemp -d /tmp/bipedevo-slurm.XXXXXX)
  slurm_install
  command -v nsenter >/dev/null && command -v unshare >/dev/null || { echo "needs nsenter and unshare" >&2; return 1; }
  ip netns add "$(_ns br)"
  ip -n "$(_ns br)" link add br0 type bridge
  ip -n "$(_ns br)" link set br0 up
  _attach "$(_ns ctl)" "$CTL_ADDR"
  _attach "$(_ns login)" "$LOGIN_ADDR"
  for n in $(seq 1 "$nodes"); do
    _attach "$(_ns "n$n")" "$(node_addr "$n")"
    names+=("$(node_name "$n")")
    node_lines+="NodeName=$(node_name "$n") NodeAddr=$(node_addr "$n") CPUs=$cpus RealMemory=1024 State=UNKNOWN"$'\n'
  done
  munge_start
  host=$(hostname -s)
  mkdir -p "$CLUSTER_DIR"/{state,spool,log,run}
  local IFS=,
  cat > "$CLUSTER_DIR/slurm.conf" <<CONF
ClusterName=$CLUSTER_PREFIX
SlurmctldHost=$host($CTL_ADDR)
$(slurm_conf_common)
JobCompLoc=$CLUSTER_DIR/log/jobcomp.txt
StateSaveLocation=$CLUSTER_DIR/state
SlurmdSpoolDir=$CLUSTER_DIR/spool/%n
SlurmctldPidFile=$CLUSTER_DIR/run/slurmctld.pid
SlurmdPidFile=$CLUSTER_DIR/run/slurmd-%n.pid
SlurmctldLogFile=$CLUSTER_DIR/log/slurmctld.log
SlurmdLogFile=$CLUSTER_DIR/log/slurmd-%n.log
ReturnToService=2
SlurmdTimeout=${CLUSTER_SLURMD_TIMEOUT:-10}
MessageTimeout=5
KillWait=5
MinJobAge=5
JobRequeue=1
$node_lines
PartitionName=test Nodes=${names[*]} Default=YES MaxTime=INFINITE State=UP
CONF
  unset IFS
  nsenter --net="/var/run/netns/$(_ns ctl)" /usr/sbin/slurmctld -f "$CLUSTER_DIR/slurm.conf"
  for n in $(seq 1 "$nodes"); do _slurmd "$n"; done
  for _ in $(seq 1 150); do
    [ "$(in_login sinfo -h -N -o '%T' 2>/dev/null | grep -c '^idle$')" -eq "$nodes" ] && return 0
    sleep 0.2
  done
  echo "the cluster did not become idle:" >&2
  in_login sinfo -N >&2 || true
  return 1
}

in_login() { nsenter --net="/var/run/netns/$(_ns login)" env SLURM_CONF="$CLUSTER_DIR/slurm.conf" "$@"; }
on_node() { local n=$1; shift; nsenter --net="/var/run/netns/$(_ns "n$n")" "$@"; }

node_kill() {
  local pids
  # Again until none is left: a process forked while the list was read escapes one pass.
  for _ in $(seq 1 50); do
    pids=$(ip netns pids "$(_ns "n$1")" 2>/dev/null || true)
    [ -n "$pids" ] || return 0
    # shellcheck disable=SC2086
    kill -9 $pids 2>/dev/null || true
    sleep 0.1
  done
}

node_start() { _slurmd "$1" "${2:-}"; }  # node_start N [DIR]: see _slurmd

# node_wait_idle N: until slurmctld has node N idle again (60 s)
node_wait_idle() {
  for _ in $(seq 1 300); do
    [ "$(node_state "$1")" = idle ] && return 0
    sleep 0.2
  done
  return 1
}

# node_state N: its state as slurmctld sees it (idle, allocated, down*, ...)
node_state() { in_login sinfo -h -n "$(node_name "$1")" -o '%T' 2>/dev/null; }

cluster_down() {
  [ -n "${CLUSTER_DIR:-}" ] || return 0
  local f
  for f in "$CLUSTER_DIR"/run/*.pid; do [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true; done
  sleep 0.5
  for n in $(seq 1 "$CLUSTER_NODES"); do node_kill "$n"; done
  for ns in ctl login; do
    local pids; pids=$(ip netns pids "$(_ns "$ns")" 2>/dev/null || true)
    # shellcheck disable=SC2086
    [ -n "$pids" ] && kill -9 $pids 2>/dev/null || true
  done
  munge_stop
  for n in $(seq 1 "$CLUSTER_NODES"); do ip netns del "$(_ns "n$n")" 2>/dev/null || true; done
  for ns in ctl login br; do ip netns del "$(_ns "$ns")" 2>/dev/null || true; done
  rm -rf "$CLUSTER_DIR"
}

# cluster_wait JOB SECONDS: until the job has left the queue
cluster_wait() {
  local job=$1 limit=$2 queue
  for _ in $(seq 1 $((limit * 5))); do
    # Gone from the queue, or purged (MinJobAge); a squeue that fails otherwise (a timeout of a
    # busy slurmctld) says nothing, so ask again.
    if queue=$(in_login squeue -h -j "$job" 2>&1); then
      [ -z "$queue" ] && return 0
    else
      case $queue in *"Invalid job id"*) return 0 ;; esac
    fi
    sleep 0.2
  done
  return 1
}
