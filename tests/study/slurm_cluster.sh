#!/usr/bin/env bash
# Start / stop a real single-node Slurm cluster (slurmctld + slurmd + munged),
# loopback only, everything under one directory, for tests.
#
#   slurm_cluster.sh available     exit 0 if the binaries are installed, else 1
#   slurm_cluster.sh start DIR     start a cluster in DIR (fresh folder); the last
#                                  stdout line is "export SLURM_CONF=DIR/slurm.conf"
#   slurm_cluster.sh stop DIR      cancel all jobs, shut everything down, wait
#                                  until every process is gone; idempotent, exit 0
#
# Needs root (SlurmUser=root) and Debian's packages:
#   apt-get install -y slurmctld slurmd slurm-client munge
# Nothing is exported globally: clients use SLURM_CONF=DIR/slurm.conf.
#
# Optional environment for `start`:
#   SLURM_CLUSTER_CPUS     CPUs the node advertises (default: nproc). A value larger
#                          than nproc lets more array tasks run at once (the config
#                          then uses SlurmdParameters=config_overrides).
#   SLURM_CLUSTER_TIMEOUT  seconds to wait for the node to become idle and the
#                          warm-up job to finish (default 60)
#   SLURM_CLUSTER_WARMUP   0 to skip the warm-up job (default 1: `start` runs one
#                          tiny job, JobId 1, name slurm_cluster_warmup, before
#                          returning, so that success means jobs really run)
#
# The process tracking and task plugins are proctrack/linuxproc and task/none: the cgroup ones fail every job
# here without systemd's cgroup tree, and Slurm then reports the jobs COMPLETED with exit code 0 while the node
# drains, so a test must check what its jobs wrote, not only their state. munged wants every folder above its
# socket searchable by all (DIR is made 0755), and the socket path must fit in 108 bytes (DIR <= 70 chars).
# Finished jobs stay visible to `scontrol show job` for MinJobAge = 300 s (there is no accounting database).
#
# Every daemon is started with SLURM_CLUSTER_DIR=DIR in its environment, and
# `stop` kills any leftover process carrying that marker (slurmstepd, job steps,
# daemons whose pid file is gone), so a half-started or crashed cluster is still
# cleaned up completely.

set -u
export PATH="$PATH:/usr/sbin:/sbin"

log() { printf 'slurm_cluster: %s\n' "$*" >&2; }
die() { log "ERROR: $*"; exit 1; }

DAEMONS=(slurmctld slurmd munged)
CLIENTS=(sbatch squeue scontrol scancel sinfo munge mungekey)

cmd_available() {
  local missing=() b
  for b in "${DAEMONS[@]}" "${CLIENTS[@]}"; do
    command -v "$b" >/dev/null 2>&1 || missing+=("$b")
  done
  if ((${#missing[@]})); then
    echo "slurm_cluster: missing: ${missing[*]} (apt-get install -y slurmctld slurmd slurm-client munge)" >&2
    return 1
  fi
  return 0
}

# A free TCP port below the ephemeral range (so it cannot clash with outgoing
# connections), not already used by any socket on this machine.
free_port() {
  local avoid="$1" used p i
  used=$(ss -Htan 2>/dev/null | awk '{n=split($4,a,":"); print a[n]}')
  for i in $(seq 1 200); do
    p=$((20000 + RANDOM % 12000))
    [[ "$p" == "$avoid" ]] && continue
    grep -qx "$p" <<<"$used" && continue
    # A port that accepts a connection is in use, whatever ss says.
    (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null && continue
    echo "$p"; return 0
  done
  return 1
}

alive() { [[ -n "${1:-}" ]] && kill -0 "$1" 2>/dev/null && ! is_zombie "$1"; }
# Field N of /proc/PID/stat counted after the "(comm)" field (1 = state, 2 = ppid).
stat_field() { local s; s=$(cat 2>/dev/null <"/proc/$1/stat") || return 1; s=${s##*) }; awk -v n="$2" '{print $n}' <<<"$s"; }
is_zombie() { [[ "$(stat_field "$1" 1)" == Z ]]; }
pid_of() { [[ -s "$1" ]] && tr -dc '0-9' <"$1"; }

# Ancestors of this script (never to be killed, even if they exported SLURM_CONF).
ancestors() {
  local p=$$
  while [[ -n "$p" && "$p" != 0 ]]; do
    echo "$p"
    p=$(stat_field "$p" 2)
  done
}

# PIDs of live processes that belong to the cluster in $1:
#  - environment has SLURM_CLUSTER_DIR=$1 (set on every daemon we start), or
#  - environment has SLURM_CONF=$1/slurm.conf and the process is a Slurm daemon
#    (slurmstepd overwrites the start of its environment with its title, so the
#    marker can be lost there) or a job process (it has SLURM_JOB_ID).
# Never this script or its ancestors.
marked_pids() {
  local dir="$1" f pid env comm anc
  anc=" $(ancestors | tr '\n' ' ') $BASHPID "
  for f in /proc/[0-9]*/environ; do
    pid=${f#/proc/}; pid=${pid%/environ}
    [[ "$anc" == *" $pid "* ]] && continue
    grep -qaF "$dir" "$f" 2>/dev/null || continue   # cheap pre-filter
    env=$(tr '\0' '\n' 2>/dev/null <"$f") || continue
    comm=$(cat "/proc/$pid/comm" 2>/dev/null)
    if grep -qxF "SLURM_CLUSTER_DIR=$dir" <<<"$env" \
       || { grep -qxF "SLURM_CONF=$dir/slurm.conf" <<<"$env" \
            && { [[ "$comm" == slurm* || "$comm" == munged ]] || grep -q '^SLURM_JOB_ID=' <<<"$env"; }; }; then
      is_zombie "$pid" || echo "$pid"
    fi
  done
}

# wait_gone SECONDS PID... : true when all are gone within SECONDS
wait_gone() {
  local t="$1"; shift
  local end=$((SECONDS + t)) p any
  while :; do
    any=0
    for p in "$@"; do alive "$p" && any=1; done
    ((any == 0)) && return 0
    ((SECONDS >= end)) && return 1
    sleep 0.2
  done
}

cmd_start() {
  local dir="${1:-}"
  [[ -n "$dir" ]] || die "usage: $0 start DIR"
  cmd_available || die "Slurm/munge binaries missing"
  [[ $(id -u) -eq 0 ]] || die "must run as root (SlurmUser=root, slurmd needs root)"
  mkdir -p "$dir" || die "cannot create $dir"
  dir=$(cd "$dir" && pwd -P) || die "cannot resolve $dir"
  [[ -e "$dir/slurm.conf" ]] && die "$dir already holds a cluster (slurm.conf exists); use a fresh folder"
  [[ "$dir" =~ [[:space:]] ]] && die "DIR must not contain whitespace (slurm.conf paths): '$dir'"
  # Unix sockets live in DIR/munge and DIR/spool; their paths must fit in 108 bytes.
  ((${#dir} <= 70)) || die "DIR path too long for unix sockets (${#dir} > 70 chars): $dir"

  # From here on, any failure tears down what was started.
  trap 'rc=$?; if ((rc != 0)); then log "start failed, cleaning up $dir"; cmd_stop "$dir" >&2; fi' EXIT

  local host cpus nodecpus extra_params="" ctld_port slurmd_port timeout
  host=$(hostname -s) || die "hostname -s failed"
  cpus=$(nproc)
  nodecpus="${SLURM_CLUSTER_CPUS:-$cpus}"
  [[ "$nodecpus" =~ ^[1-9][0-9]*$ ]] || die "SLURM_CLUSTER_CPUS must be a positive integer"
  ((nodecpus > cpus)) && extra_params="SlurmdParameters=config_overrides"
  timeout="${SLURM_CLUSTER_TIMEOUT:-60}"

  # munged insists that every folder above its socket is searchable by all.
  chmod 0755 "$dir"
  mkdir -p "$dir"/{munge,state,spool,log,run,jobs} || die "mkdir under $dir failed"
  chmod 0755 "$dir/munge"
  chmod 0777 "$dir/jobs"   # a convenient place for job output

  # --- munge -----------------------------------------------------------
  local mk="$dir/munge/munge.key" msock="$dir/munge/munge.socket"
  dd if=/dev/urandom of="$mk" bs=1024 count=1 status=none || die "cannot write munge key"
  chmod 0400 "$mk"
  SLURM_CLUSTER_DIR="$dir" munged --force \
    --socket="$msock" --key-file="$mk" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/munge/munged.seed" \
    >>"$dir/log/munged.out" 2>&1 || die "munged failed to start: $(tail -3 "$dir/log/munged.log" 2>/dev/null)"
  local i
  for i in $(seq 1 50); do
    munge -n -S "$msock" 2>/dev/null | unmunge -S "$msock" >/dev/null 2>&1 && break
    sleep 0.1
  done
  munge -n -S "$msock" 2>/dev/null | unmunge -S "$msock" >/dev/null 2>&1 \
    || die "munged does not answer on $msock: $(tail -3 "$dir/log/munged.log" 2>/dev/null)"

  # --- slurm.conf ------------------------------------------------------
  ctld_port=$(free_port 0) || die "no free port"
  slurmd_port=$(free_port "$ctld_port") || die "no free port"
  : >"$dir/plugstack.conf"
  cat >"$dir/slurm.conf" <<EOF
# Generated by slurm_cluster.sh for a throw-away test cluster in $dir
ClusterName=rodtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$msock
CredType=cred/munge
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$dir/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobContainerType=job_container/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
MinJobAge=300
KillWait=2
InactiveLimit=0
SlurmctldTimeout=30
SlurmdTimeout=60
MailProg=/bin/true
$extra_params
NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$nodecpus RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$dir/slurm.conf"   # for this script's own clients only

  # --- daemons (foreground mode in the background: we know their pids) --
  SLURM_CLUSTER_DIR="$dir" setsid slurmctld -D -c -f "$dir/slurm.conf" \
    </dev/null >>"$dir/log/slurmctld.out" 2>&1 &
  echo $! >"$dir/run/slurmctld.bgpid"
  local ok=0
  for i in $(seq 1 100); do
    alive "$(pid_of "$dir/run/slurmctld.bgpid")" || break
    if scontrol ping 2>/dev/null | grep -q 'is UP'; then ok=1; break; fi
    sleep 0.2
  done
  ((ok)) || die "slurmctld did not come up: $(tail -5 "$dir/log/slurmctld.log" "$dir/log/slurmctld.out" 2>/dev/null)"

  SLURM_CLUSTER_DIR="$dir" setsid slurmd -D -f "$dir/slurm.conf" -N "$host" \
    </dev/null >>"$dir/log/slurmd.out" 2>&1 &
  echo $! >"$dir/run/slurmd.bgpid"

  local state="" end=$((SECONDS + timeout))
  while ((SECONDS < end)); do
    alive "$(pid_of "$dir/run/slurmd.bgpid")" || die "slurmd died: $(tail -5 "$dir/log/slurmd.log" "$dir/log/slurmd.out" 2>/dev/null)"
    alive "$(pid_of "$dir/run/slurmctld.bgpid")" || die "slurmctld died: $(tail -5 "$dir/log/slurmctld.log" 2>/dev/null)"
    state=$(sinfo -h -N -n "$host" -o '%T' 2>/dev/null | head -1)
    [[ "$state" == idle ]] && break
    sleep 0.3
  done
  [[ "$state" == idle ]] || die "node $host not idle after ${timeout}s (state '$state'): $(scontrol show node "$host" 2>&1 | grep -E 'State|Reason')"

  # Warm-up: run one tiny job end to end, so that a successful start means jobs
  # really run (slurmstepd, munge credentials, spool dir) and the scheduler is
  # past its start-up pause (the first job after slurmctld starts otherwise
  # waits ~2-3 s). It keeps JobId 1 and stays visible in `squeue -t all` for
  # MinJobAge seconds, under the name slurm_cluster_warmup.
  if [[ "${SLURM_CLUSTER_WARMUP:-1}" != 0 ]]; then
    # A launch failure (e.g. a plugin that fails in slurmstepd) can still end
    # as JobState=COMPLETED with the node drained: so check that the job's
    # script really ran, and that the node is idle again afterwards.
    local wj wstate="" wok="$dir/run/warmup.ok"
    wj=$(sbatch --parsable --job-name=slurm_cluster_warmup --chdir="$dir/jobs" \
           --output="$dir/log/warmup.out" --wrap "echo ok > '$wok'" 2>&1) || die "warm-up sbatch failed: $wj"
    end=$((SECONDS + timeout))
    while ((SECONDS < end)); do
      wstate=$(scontrol show job -o "$wj" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2)
      case "$wstate" in COMPLETED|FAILED|CANCELLED|NODE_FAIL|TIMEOUT|BOOT_FAIL|OUT_OF_MEMORY) break ;; esac
      sleep 0.2
    done
    state=$(sinfo -h -N -n "$host" -o '%T' 2>/dev/null | head -1)
    [[ "$wstate" == COMPLETED && -s "$wok" && "$state" == idle ]] \
      || die "warm-up job $wj did not run (state '$wstate', node '$state'): $(grep -h error "$dir/log/slurmd.log" 2>/dev/null | grep -v pmix | tail -5)"
  fi

  trap - EXIT
  log "cluster up in $dir (node $host, $nodecpus CPUs, slurmctld :$ctld_port, slurmd :$slurmd_port)"
  echo "export SLURM_CONF=$dir/slurm.conf"
}

# ours PID NAME DIR: PID is a live NAME process of the cluster in DIR (guards
# against a pid file whose pid has since been reused by something else).
ours() {
  [[ -n "$1" ]] && alive "$1" || return 1
  [[ "$(cat "/proc/$1/comm" 2>/dev/null)" == "$2" ]] || return 1
  tr '\0' ' ' 2>/dev/null <"/proc/$1/cmdline" | grep -qF "$3"
}

cmd_stop() {
  local dir="${1:-}"
  [[ -n "$dir" ]] || { log "usage: $0 stop DIR"; return 0; }
  [[ -d "$dir" ]] || return 0
  dir=$(cd "$dir" && pwd -P) || return 0
  local conf="$dir/slurm.conf" t0=$SECONDS
  local ctld="" slurmd="" munged_pid="" p
  for p in $(pid_of "$dir/run/slurmctld.bgpid") $(pid_of "$dir/run/slurmctld.pid"); do
    ours "$p" slurmctld "$dir" && { ctld=$p; break; }
  done
  for p in $(pid_of "$dir/run/slurmd.bgpid") $(pid_of "$dir/run/slurmd.pid"); do
    ours "$p" slurmd "$dir" && { slurmd=$p; break; }
  done
  p=$(pid_of "$dir/munge/munged.pid"); ours "$p" munged "$dir" && munged_pid=$p

  if [[ -f "$conf" && -n "$ctld" ]]; then
    export SLURM_CONF="$conf"
    # Cancel every job (all run as root here; by id too, to be sure) and give
    # them a bounded time to finish.
    local end=$((SECONDS + 20)) q ids
    timeout 10 scancel --quiet --user=root >/dev/null 2>&1
    while ((SECONDS < end)) && alive "$ctld"; do
      # Jobs not yet finished (pending, running, completing, suspended, ...).
      q=$(timeout 5 squeue -h -t all -o '%F %T' 2>/dev/null | grep -Ev ' (COMPLETED|CANCELLED|FAILED|TIMEOUT|NODE_FAIL|PREEMPTED|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE)$')
      [[ -z "$q" ]] && break
      ids=$(awk '{print $1}' <<<"$q" | sort -u)
      timeout 5 scancel --quiet $ids >/dev/null 2>&1
      sleep 0.3
    done
    # Stops slurmctld and the slurmd it knows about.
    timeout 10 scontrol shutdown >/dev/null 2>&1 && wait_gone 10 $ctld $slurmd
  fi

  # Daemons still there: polite, then forceful, by pid.
  for p in $slurmd $ctld; do alive "$p" && kill -TERM "$p" 2>/dev/null; done
  wait_gone 5 $ctld $slurmd || for p in $slurmd $ctld; do alive "$p" && kill -KILL "$p" 2>/dev/null; done

  # Leftovers of this cluster (slurmstepd and job processes after a crash,
  # daemons whose pid file was lost), found by their environment; munged last,
  # since slurmstepd may still need it while it winds down.
  local left
  left=$(marked_pids "$dir" | grep -vx "${munged_pid:-none}")
  if [[ -n "$left" ]]; then
    kill -TERM $left 2>/dev/null
    wait_gone 3 $left || kill -KILL $left 2>/dev/null
  fi
  if [[ -n "$munged_pid" ]]; then
    kill -TERM "$munged_pid" 2>/dev/null
    wait_gone 5 "$munged_pid" || kill -KILL "$munged_pid" 2>/dev/null
  fi
  left="$left $(marked_pids "$dir")"
  kill -KILL $(marked_pids "$dir") 2>/dev/null
  wait_gone 5 $ctld $slurmd $munged_pid $left
  left=$(marked_pids "$dir")
  [[ -n "$left" ]] && log "WARNING: processes of $dir still alive: $left"
  rm -f "$dir/munge/munge.socket" "$dir/munge/munge.socket.lock"
  [[ -f "$conf" ]] && log "cluster in $dir stopped ($((SECONDS - t0))s)"
  return 0
}

case "${1:-}" in
  available) cmd_available ;;
  start) shift; cmd_start "$@" ;;
  stop) shift; cmd_stop "$@"; exit 0 ;;
  *) echo "usage: $0 {available|start DIR|stop DIR}" >&2; exit 2 ;;
esac
