#!/bin/bash
# A real single-node Slurm (Debian 12's slurm-wlm and munge) runs the array
# script of docs/experiments.md over `skillseq sweep --emit-jobs` of a 3-run
# study: task 1 is cancelled with scancel mid-run (after its first checkpoint)
# and resubmitted alone; then every run's CSVs and `aggregate`'s summary.csv
# must equal, byte for byte, those of a plain `compare` of the same study.
# The daemons (munged, slurmctld, slurmd) are this test's own: config, keys,
# sockets, state and logs under WORK, ports of their own; all are stopped on
# exit, also on failure. Exits 77 (skipped) only without the packages or root.
# Usage: slurm_array_test.sh SKILLSEQ_CLI SOURCE_DIR WORK_DIR
set -euo pipefail
cli=${1:?skillseq binary}; src=${2:?source dir}; work=${3:?work dir}
for tool in munged slurmctld slurmd sbatch scancel squeue scontrol sinfo; do
  command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] || {
    echo "slurm_array_test: skipped: no $tool (make deps installs slurm-wlm and munge)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "slurm_array_test: skipped: slurmd needs root"; exit 77; }
export PATH=/usr/sbin:$PATH
rm -rf "$work"
mkdir -p "$work"/{munge,spool,state,log}
chmod 700 "$work" "$work/munge"
work=$(cd "$work" && pwd)
fail() { echo "slurm_array_test: FAIL: $*"; exit 1; }

stop_daemons() {
  set +e
  if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then
    # Jobs first (slurmd leaves running steps behind when it stops).
    scancel --quiet --partition=skillseq 2>/dev/null
    for _ in $(seq 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
  fi
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
}
on_exit() {
  rc=$?
  stop_daemons
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then
    for f in "$work"/log/*.log; do echo "--- $f (last 15 lines)"; tail -15 "$f"; done
  fi
  exit "$rc"
}
trap on_exit EXIT

# munge: a key of our own and a daemon on our own socket.
dd if=/dev/urandom of="$work/munge/key" bs=1024 count=1 status=none
chmod 400 "$work/munge/key"
munged --force --socket="$work/munge/socket" --key-file="$work/munge/key" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/log/munged.log" --seed-file="$work/munge/seed"
munge --socket="$work/munge/socket" -n | unmunge --socket="$work/munge/socket" >/dev/null \
  || fail "munge cannot encode and decode a credential"

node=$(hostname -s)
base=$(( 20000 + ($$ % 10000) * 2 ))  # two ports of our own: a system Slurm or another run of this test may be up
cat > "$work/slurm.conf" <<CONF
ClusterName=skillseqtest
SlurmctldHost=$node
SlurmctldPort=$base
SlurmdPort=$((base + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/socket
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmdSpoolDir=$work/spool
StateSaveLocation=$work/state
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
NodeName=$node CPUs=2 RealMemory=4000 State=UNKNOWN
PartitionName=skillseq Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -i
slurmd -N "$node"
for i in $(seq 60); do
  state=$(sinfo -h -o %t 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fail "the node is '$state', not idle, after 30 s"
echo "slurm_array_test: slurmctld and slurmd up on $node (ports $base, $((base + 1)))"

# The study: 3 runs of the real task, short enough for a test, long enough to cancel one mid-run.
cat > "$work/study.yaml" <<YAML
learner: $src/data/experiments/learner.yaml
steps: 300
seeds: [1, 2, 3]
eval: {every: 150, episodes: 2}
jobs: 2
methods:
  - improved
YAML
t0=$(date +%s)
"$cli" compare --config "$work/study.yaml" -j 2 --no-plots --out "$work/ref" > "$work/log/compare.log" 2>&1 \
  || fail "the plain compare failed"
echo "slurm_array_test: plain compare in $(( $(date +%s) - t0 )) s"
"$cli" sweep --config "$work/study.yaml" --out "$work/out" --emit-jobs "$work/jobs.txt" 2> "$work/log/sweep.log"
[ "$(wc -l < "$work/jobs.txt")" -eq 3 ] || fail "sweep wrote $(wc -l < "$work/jobs.txt") job lines, not 3"

# The array script exactly as docs/experiments.md shows it; the command line sets the array size.
awk '/^#!\/bin\/bash/ {on = 1} on && /^```/ {exit} on {print}' "$src/docs/experiments.md" > "$work/array.sh"
grep -q '^#SBATCH --array=' "$work/array.sh" && grep -q 'SLURM_ARRAY_TASK_ID' "$work/array.sh" \
  || fail "no array script found in docs/experiments.md"
submit() { sbatch --parsable --chdir="$work" --output="$work/log/slurm-%A_%a.log" "$@" "$work/array.sh"; }
wait_job() {
  for _ in $(seq 600); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  fail "job $1 still queued or running after 300 s"
}
job=$(submit --array=1-3%2)
run1="$work/out/runs/improved/seed1"
for _ in $(seq 600); do [ -f "$run1/checkpoint.txt" ] && break; sleep 0.2; done
[ -f "$run1/checkpoint.txt" ] || fail "task 1 wrote no checkpoint within 120 s"
scancel "${job}_1"
for _ in $(seq 100); do
  scontrol show job "${job}_1" 2>/dev/null | grep -q 'JobState=CANCELLED' && break
  sleep 0.2
done
scontrol show job "${job}_1" | grep -q 'JobState=CANCELLED' || fail "task 1 is not CANCELLED after scancel"
wait_job "$job"
[ ! -e "$run1.done" ] || fail "the cancelled run has a marker"
[ -f "$run1/run.lock" ] || fail "the cancelled run left no lock (was it cancelled mid-run?)"
echo "slurm_array_test: task 1 cancelled mid-run at $(tail -1 "$run1/episodes.csv" | cut -d, -f2) steps; resubmitting it"
job2=$(submit --array=1)
wait_job "$job2"
grep -q "took over .*run.lock" "$work/out/logs/improved_seed1.log" \
  || fail "the resubmitted task did not take over the cancelled task's lock"

for s in 1 2 3; do
  [ -e "$work/out/runs/improved/seed$s.done" ] || fail "seed $s has no marker"
  [ ! -e "$work/out/runs/improved/seed$s/run.lock" ] || fail "seed $s left its lock"
  for f in episodes.csv eval.csv sources.csv checkpoint.txt; do
    cmp -s "$work/ref/runs/improved/seed$s/$f" "$work/out/runs/improved/seed$s/$f" \
      || fail "seed $s $f differs from the plain compare's"
  done
done
"$cli" aggregate --no-plots "$work/out" > "$work/log/aggregate.log" 2>&1 || fail "aggregate failed"
cmp -s "$work/ref/summary.csv" "$work/out/summary.csv" || fail "aggregate's summary.csv differs from compare's"
echo "slurm_array_test: 3 runs through sbatch (one scancel'led and resubmitted) equal the plain compare's" \
     "(episodes, eval, sources, checkpoint, summary.csv) in $(( $(date +%s) - t0 )) s"
