#!/usr/bin/env bash
# make test-slurm: the pipeline's MD through a real SLURM, a one-node cluster started here.
#
#   tools/slurm-test.sh KNUDSEN
#
# In a temporary directory it writes a munge key and a slurm.conf (this machine as the one node
# with its CPUs, proctrack/linuxproc, task/none, select/cons_tres, free ports), starts munged,
# slurmctld and slurmd, and then, in copies of the pipeline's make files there:
#   1. runs three quick MD scenes and a relaxation run with SCHEDULER=slurm (fig1, 4 replicas;
#      fig3a, one trace; fig5-N187, cut to 4 replicas; fig1's relaxation from the packed start),
#      the replicas split into one-replica shards, and compares every profile and trace, bit for
#      bit, with the local quick data in data/ (made first if missing). They cover every kind of
#      run the pipeline sends to a scheduler; all of the quick data would be some 90 jobs and
#      minutes more of make test for nothing new;
#   2. runs fig1 at ten times the quick length the same way, stops one of its four shards with
#      scancel --signal=TERM while it runs, and compares the merged result, resumed, with a local
#      run of the same length.
# At the end, or on any failure, it cancels its jobs and stops the three daemons it started, by
# their process ids. It needs root (slurmd starts the jobs) and the packages of the group slurm in
# tools/debian-packages.txt. Nothing is left behind outside the temporary directory, which is
# removed when the test passes.
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
kn=$(realpath "${1:-$here/build/knudsen}")
fail() {
  echo "test-slurm: $*" >&2
  exit 1
}
[[ $(id -u) -eq 0 ]] || fail "needs root: slurmd starts the jobs as their users"
[[ -x $kn ]] || fail "no binary $kn (make build)"
for c in munged mungekey slurmctld slurmd srun squeue scancel scontrol sinfo; do
  command -v "$c" >/dev/null || fail "$c not found: install the group slurm of tools/debian-packages.txt"
done

work=$(mktemp -d /tmp/knudsen-slurm.XXXXXX)
# munged insists that every directory above its socket can be entered by everyone.
chmod 711 "$work"
mkdir -m 755 "$work/run"
mkdir -p "$work/state" "$work/spool"
pids=()
passed=0
stop_all() {
  if [[ -f $work/slurm.conf ]]; then
    SLURM_CONF=$work/slurm.conf scancel --quiet --full --user=root 2>/dev/null
    for _ in $(seq 50); do
      [[ -z $(SLURM_CONF=$work/slurm.conf squeue -h 2>/dev/null) ]] && break
      sleep 0.2
    done
  fi
  local p
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$p" 2>/dev/null && kill -KILL "$p" 2>/dev/null
    wait "$p" 2>/dev/null
  done
  if ((passed)); then rm -rf "$work"; else echo "test-slurm: logs kept in $work" >&2; fi
}
trap stop_all EXIT
trap 'exit 1' INT TERM

# A free TCP port above 20000.
free_port() {
  local p
  for _ in $(seq 100); do
    p=$((20000 + RANDOM % 20000))
    ss -ltnH "( sport = :$p )" 2>/dev/null | grep -q . || { echo "$p"; return; }
  done
  fail "no free TCP port found"
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
[[ $slurmd_port != "$ctld_port" ]] || slurmd_port=$((ctld_port + 1))
node=$(hostname -s)
cpus=$(nproc)

mungekey --create --keyfile="$work/munge.key" || fail "mungekey could not write $work/munge.key"
munged --foreground --socket="$work/run/munge.socket" --key-file="$work/munge.key" \
  --pid-file="$work/munged.pid" --seed-file="$work/munged.seed" --log-file="$work/munged.log" \
  >"$work/munged.out" 2>&1 &
pids+=($!)
cat >"$work/slurm.conf" <<EOF
# A one-node SLURM for tools/slurm-test.sh; everything it writes stays in $work.
ClusterName=knudsen-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/run/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$work/slurm.conf

# Waits up to 30 s for a condition; fails with one line naming the daemon and its log.
wait_for() {
  local what=$1 log=$2
  shift 2
  for _ in $(seq 150); do
    "$@" >/dev/null 2>&1 && return 0
    sleep 0.2
  done
  fail "$what did not come up within 30 s (log: $log)"
}
wait_for munged "$work/munged.log" bash -c "munge --socket='$work/run/munge.socket' -n | unmunge --socket='$work/run/munge.socket'"
slurmctld -D -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 &
pids+=($!)
wait_for slurmctld "$work/slurmctld.log" bash -c 'scontrol ping | grep -q UP'
slurmd -D -f "$SLURM_CONF" >"$work/slurmd.out" 2>&1 &
pids+=($!)
wait_for slurmd "$work/slurmd.log" bash -c "sinfo -h -n '$node' -o %T | grep -qx idle"
echo "test-slurm: munged, slurmctld and slurmd up (pids ${pids[*]}), node $node with $cpus CPUs"

# A copy of the pipeline's make files, using this build.
tree() {
  mkdir -p "$work/$1/paper"
  cp "$here/Makefile" "$work/$1/"
  cp -r "$here"/paper/*.mk "$here/paper/scenes" "$here/paper/checks.json" "$work/$1/paper/"
  cp -r "$here/tools" "$work/$1/"
  mkdir -p "$work/$1/data"
}
pipeline() {
  local dir=$1
  shift
  make --no-print-directory -C "$work/$dir" BUILD="$(dirname "$kn")" "$@"
}
# The profile and trace of two md results, bit for bit.
same() {
  local a=$1 b=$2 key
  for key in /profile /trace; do
    cmp -s <("$kn" extract --in "$a" --key "$key") <("$kn" extract --in "$b" --key "$key") || return 1
  done
}

# 1. Three quick MD scenes and a relaxation run through SLURM against the local run.
scenes=(data/fig1-quick.json data/fig3a-quick.json data/fig5-N187-quick.json data/fig1-relax-cluster-quick.json)
make --no-print-directory -C "$here" FIDELITY=quick "${scenes[@]}" >"$work/local-quick.log" 2>&1 \
  || fail "the local quick MD data failed (log: $work/local-quick.log)"
tree slurm
t0=$(date +%s)
pipeline slurm -j4 FIDELITY=quick SCHEDULER=slurm SHARD_HOURS=0.0001 "${scenes[@]}" >"$work/quick.log" 2>&1 \
  || fail "make ${scenes[*]} FIDELITY=quick SCHEDULER=slurm failed (log: $work/quick.log)"
runs=0
for f in "$work"/slurm/data/*-quick.json; do
  name=$(basename "$f")
  [[ $name == *-shard* ]] && continue
  [[ -f $here/data/$name ]] || fail "data/$name: made through SLURM but not locally"
  same "$f" "$here/data/$name" || fail "data/$name: the SLURM run differs from the local one"
  runs=$((runs + 1))
done
shards=$(ls "$work"/slurm/data/*-shard*-quick.json 2>/dev/null | wc -l)
jobs=$(grep -c "^slurm: knudsen-" "$work/quick.log")
grep -q "^slurm: knudsen-fig1-relax-cluster" "$work/quick.log" || fail "the relaxation run did not go to SLURM (log: $work/quick.log)"
((runs == ${#scenes[@]} && shards > 0)) || fail "expected merged shards among the quick runs (runs $runs, shards $shards)"
echo "test-slurm: $runs quick MD runs through SLURM ($jobs jobs, $shards of them shards merged) in $(($(date +%s) - t0)) s: every profile and trace identical to the local run"

# 2. One shard of fig1 stopped by SIGTERM while it runs, resumed, merged, against a local run.
long=(FIDELITY=quick QUICK_SCALE=0.5)
tree local
pipeline local "${long[@]}" data/fig1-quick.json >"$work/local.log" 2>&1 || fail "the local fig1 run failed (log: $work/local.log)"
rm -f "$work"/slurm/data/fig1-*quick*
pipeline slurm -j4 "${long[@]}" SCHEDULER=slurm SHARD_HOURS=0.0001 data/fig1-quick.json >"$work/interrupt.log" 2>&1 &
make_pid=$!
# The job of shard 1 once its knudsen process catches SIGTERM (SigCgt bit 15), i.e. is running.
catching() {
  local p mask
  for p in $(scontrol listpids "$1" 2>/dev/null | awk 'NR > 1 { print $1 }'); do
    [[ $(readlink "/proc/$p/exe" 2>/dev/null) == "$kn" ]] || continue
    mask=$(awk '/^SigCgt:/ { print $2 }' "/proc/$p/status" 2>/dev/null)
    (((16#${mask:-0} >> 14) & 1)) && return 0
  done
  return 1
}
job=''
for _ in $(seq 1200); do
  job=$(squeue -h -t RUNNING -o "%i %j" | awk '$2 ~ /^knudsen-fig1-shard1@/ { print $1 }')
  [[ -n $job ]] && catching "$job" && break
  job=''
  kill -0 $make_pid 2>/dev/null || break
  sleep 0.05
done
[[ -n $job ]] || fail "the shard knudsen-fig1-shard1 was never seen running (log: $work/interrupt.log)"
limits=$(scontrol show job "$job" | grep -oE "(NumCPUs|TimeLimit)=[^ ]+" | tr '\n' ' ')
scancel --signal=TERM "$job" || fail "scancel --signal=TERM $job failed"
wait $make_pid || fail "make data/fig1-quick.json SCHEDULER=slurm failed after the interruption (log: $work/interrupt.log)"
[[ $limits == *NumCPUs=1* ]] || fail "job $job did not get one CPU ($limits)"
grep -q "knudsen-fig1-shard1: stopped by SLURM" "$work/interrupt.log" \
  || fail "the shard finished before the SIGTERM reached it (log: $work/interrupt.log)"
"$kn" extract --in "$work/slurm/data/fig1-shard1-quick.json" --key /meta/params/resume >/dev/null 2>&1 \
  || fail "data/fig1-shard1-quick.json was not resumed from its checkpoint"
same "$work/slurm/data/fig1-quick.json" "$work/local/data/fig1-quick.json" \
  || fail "fig1 with a shard stopped and resumed differs from the local run"
echo "test-slurm: fig1 in 4 shards, job $job ($limits) stopped by scancel --signal=TERM, resubmitted and resumed: the merged profile and trace identical to the local run"
passed=1
