# The Slurm recipe of docs/studies.md on a real Slurm: munged, slurmctld and slurmd started on
# this machine with a generated slurm.conf (in the scratch folder, on ports of their own), the
# smoke study submitted as a job array with share/slurm/submit-study.sh, one task cancelled while
# it runs, resubmitted, collected; summary.csv must equal a plain `chipdem study`'s (wall and CPU
# time columns aside). The daemons are stopped at the end, however the test ends.
# Installs Debian's slurm-wlm and munge when missing (as root, with apt-get); exit 77 (ctest's
# SKIP_RETURN_CODE) with the reason where they cannot be installed.
source "$(dirname "$0")/common.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
# The recipe in the docs is these scripts, as they are.
expect_doc_shows "$ROOT/share/slurm/submit-study.sh" "$ROOT/docs/studies.md"
expect_doc_shows "$ROOT/share/slurm/study-array.sh" "$ROOT/docs/studies.md"
skip() { [ "$failures" -eq 0 ] || finish; echo "SKIP: $*"; exit 77; }
need() { for p in munged mungekey slurmctld slurmd sbatch squeue scancel sinfo; do command -v "$p" > /dev/null || return 1; done; }
export PATH=$PATH:/usr/sbin:/sbin
if ! need; then
  [ "$(id -u)" = 0 ] && command -v apt-get > /dev/null || skip "slurm-wlm and munge are not installed, and this is not root with apt-get to install them"
  echo "installing slurm-wlm and munge"
  (export DEBIAN_FRONTEND=noninteractive; apt-get update -qq && apt-get install -y -qq --no-install-recommends slurm-wlm munge) \
    > "$WORK/apt.log" 2>&1 || skip "apt-get could not install slurm-wlm and munge: $(tail -3 "$WORK/apt.log")"
  need || skip "slurm-wlm and munge installed, but their programs are missing"
fi
[ "$(id -u)" = 0 ] || skip "slurmd needs root to start job steps"
# The job script calls `chipdem` from PATH.
CHIPDEM=$(readlink -f "$CHIPDEM")
export PATH=$(dirname "$CHIPDEM"):$PATH
T=$(mktemp -d /tmp/chipdem-slurm.XXXXXX)  # short paths: a UNIX socket's path has 108 bytes at most
chmod 700 "$T"
pids=()
stop_daemons() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2> /dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2> /dev/null || break; sleep 0.1; done
    kill -KILL "$p" 2> /dev/null
    wait "$p" 2> /dev/null
  done
  cp "$T"/*.log "$WORK"/ 2> /dev/null
  rm -rf "$T"
}
trap stop_daemons EXIT
t0=$(date +%s)

# munge, with a key and a socket of its own
mkdir -m 700 "$T/munge"
mungekey --create --keyfile="$T/munge/munge.key" || fail "mungekey failed"
munged --foreground --force --socket="$T/munge/socket" --key-file="$T/munge/munge.key" \
  --pid-file="$T/munge/munged.pid" --seed-file="$T/munge/seed" --log-file="$T/munged.log" \
  > "$T/munged.out.log" 2>&1 & pids+=($!)
for _ in $(seq 1 50); do [ -S "$T/munge/socket" ] && break; sleep 0.1; done
[ -S "$T/munge/socket" ] || { fail "munged did not start: $(tail -3 "$T/munged.log")"; finish; }

# slurm.conf: this machine as controller and its only node, 2 CPUs
port=$((20000 + ($$ % 5000) * 2))
host=$(hostname -s)
mkdir -p "$T/state" "$T/spool" "$T/jobs"
cat > "$T/slurm.conf" <<CONF
ClusterName=chipdemtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge/socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=1
MpiDefault=none
ReturnToService=2
KillWait=5
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$T/slurm.conf
slurmctld -D -i -f "$T/slurm.conf" > "$T/slurmctld.out.log" 2>&1 & pids+=($!)
slurmd -D -f "$T/slurm.conf" -N "$host" > "$T/slurmd.out.log" 2>&1 & pids+=($!)
for _ in $(seq 1 100); do sinfo -h -o %T 2> /dev/null | grep -q idle && break; sleep 0.2; done
sinfo -h -o %T 2> /dev/null | grep -q idle ||
  { fail "Slurm did not come up: $(tail -3 "$T/slurmctld.log" "$T/slurmd.log" 2> /dev/null)"; finish; }
echo "Slurm up after $(($(date +%s) - t0)) s"

STUDY=$ROOT/share/studies/smoke.toml
"$CHIPDEM" study "$STUDY" --out "$WORK/plain" --jobs 2 > /dev/null 2>&1 || fail "the plain study failed"
SUBMIT=$ROOT/share/slurm/submit-study.sh
wait_gone() {  # JOBID SECONDS: until squeue no longer lists it as pending or running
  for _ in $(seq 1 $(($2 * 5))); do
    [ -z "$(squeue -h -j "$1" -t PD,R,CG 2> /dev/null)" ] && return 0
    sleep 0.2
  done
  fail "job $1 still queued after $2 s: $(squeue -h -j "$1" 2>&1 | head -3)"
  return 1
}
cd "$T/jobs" || exit 1
read -r jid cid < <("$SUBMIT" "$STUDY" "$WORK/array") && [ -n "$cid" ] || { fail "submit-study.sh failed"; finish; }
# Cancel task 1 while its case runs: Slurm's SIGTERM makes it write a checkpoint and stop.
case1=$("$CHIPDEM" study "$STUDY" --list-cases | sed -n 2p)
[ -n "$case1" ] || { fail "no second case in $STUDY"; finish; }
for _ in $(seq 1 300); do [ -e "$WORK/array/cases/$case1/run.h5" ] && break; sleep 0.1; done
[ -e "$WORK/array/cases/$case1/run.h5" ] || fail "task 1's case never started: $(squeue 2>&1 | head -5)"
sleep 0.3
scancel "${jid}_1" || fail "scancel ${jid}_1 failed"
wait_gone "$cid" 180
[ -e "$WORK/array/cases/$case1/checkpoint.h5" ] || fail "the cancelled case $case1 left no checkpoint"
grep -q "$case1" "$T/jobs/slurm-$cid.out" 2> /dev/null ||
  fail "the collect after the cancelled task does not name its case $case1: $(tail -3 "$T/jobs/slurm-$cid.out" 2>&1)"
{ [ -e "$WORK/array/summary.csv" ] && grep -q completed "$WORK/array/summary.csv"; } ||
  fail "no summary.csv with the completed cases after the first collect"
# Resubmit the cancelled task; its collect completes the study.
read -r jid2 cid2 < <("$SUBMIT" "$STUDY" "$WORK/array" 1) && [ -n "$cid2" ] || { fail "resubmitting failed"; finish; }
wait_gone "$cid2" 180
[ -e "$WORK/array/cases/$case1/checkpoint.h5" ] && fail "the resubmitted case $case1 did not complete"
untimed() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i !~ /(wall|cpu)_time_s|particle_steps_per_s/) keep[i] = 1 }
                     { s = ""; for (i = 1; i <= NF; i++) if (i in keep) s = s $i ","; print s }' "$1"; }
if [ -e "$WORK/array/summary.csv" ]; then
  untimed "$WORK/array/summary.csv" | cmp -s - <(untimed "$WORK/plain/summary.csv") ||
    fail "the Slurm study's summary.csv differs from the plain study's: $(untimed "$WORK/array/summary.csv" | diff - <(untimed "$WORK/plain/summary.csv") | head -4)"
else
  fail "no summary.csv after the resubmitted task's collect: $(tail -3 "$T/jobs/slurm-$cid2.out" 2>&1)"
fi
rows=$(($(wc -l < "$WORK/plain/summary.csv") - 1))
echo "Slurm study of $rows cases (one cancelled and resubmitted) equal to the plain study; $(($(date +%s) - t0)) s in all"
finish
