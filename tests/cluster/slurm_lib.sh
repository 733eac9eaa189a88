# A single-node Slurm for tests: installed (apt-get, if missing), started by hand (no systemd),
# stopped by the pids in its pid files. Root only. Source it; call slurm_start, slurm_stop.

SLURM_PACKAGES=(slurm-wlm munge slurmctld slurmd slurm-client)

slurm_install() {
  local missing=()
  for p in "${SLURM_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# The slurm.conf lines every test cluster here shares (no cgroups, no accounting daemon).
slurm_conf_common() {
  cat <<'CONF'
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
CONF
}

# munge_start: munged running (started here, and SLURM_STARTED_MUNGE=1, unless one answers)
munge_start() {
  mkdir -p /run/munge /var/log/munge /var/lib/munge /etc/munge
  chown munge:munge /run/munge /var/log/munge /var/lib/munge
  [ -f /etc/munge/munge.key ] || { dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 2>/dev/null;
                                   chown munge:munge /etc/munge/munge.key; chmod 400 /etc/munge/munge.key; }
  if ! munge -n </dev/null >/dev/null 2>&1; then  # no munged answering (a zombie one does not count)
    runuser -u munge -- /usr/sbin/munged
    SLURM_STARTED_MUNGE=1
  fi
}

slurm_start() {
  slurm_install
  local host; host=$(hostname -s)
  munge_start
  mkdir -p /var/spool/slurmctld /var/spool/slurmd /var/log/slurm /run/slurm /etc/slurm
  cat > /etc/slurm/slurm.conf <<CONF
ClusterName=bipedevo-test
SlurmctldHost=$host(127.0.0.1)
$(slurm_conf_common)
JobCompLoc=/var/log/slurm/jobcomp.txt
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldPidFile=/run/slurm/slurmctld.pid
SlurmdPidFile=/run/slurm/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ReturnToService=2
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1024 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  /usr/sbin/slurmctld
  /usr/sbin/slurmd
  for _ in $(seq 1 100); do
    [ "$(sinfo -h -N -o '%T' 2>/dev/null | head -1)" = idle ] && return 0
    sleep 0.2
  done
  echo "slurm did not become idle" >&2
  return 1
}

slurm_stop() {
  for f in /run/slurm/slurmd.pid /run/slurm/slurmctld.pid; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  sleep 0.5
  munge_stop
}

# munge_stop: stops munged if munge_start started it
munge_stop() {
  if [ "${SLURM_STARTED_MUNGE:-0}" = 1 ] && [ -f /run/munge/munged.pid ]; then
    kill "$(cat /run/munge/munged.pid)" 2>/dev/null || true
  fi
}

# slurm_wait JOB SECONDS: until the job has left the queue
slurm_wait() {
  local job=$1 limit=$2
  for _ in $(seq 1 $((limit * 5))); do
    [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  return 1
}
