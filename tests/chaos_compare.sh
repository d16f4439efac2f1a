#!/usr/bin/env bash
# Chaos test of `skillseq compare`: run data/experiments/smoke.yaml once
# uninterrupted, then again under SIGKILL of the whole process group at seeded
# random moments, restarting after each kill until it completes. The results
# must be byte-identical (every run file, summary.csv and the figure data;
# not wall times, logs or the done markers, which hold wall times).
# Usage: chaos_compare.sh SKILLSEQ_CLI SOURCE_DIR WORK_DIR [SEED] [KILLS]
set -u
cli=$1 src=$2 work=$3 seed=${4:-7} kills=${5:-4}
config="$src/data/experiments/smoke.yaml"
rm -rf "$work"
mkdir -p "$work"
RANDOM=$seed  # bash's generator, seeded: the kill moments repeat for a seed

t0=$(date +%s%N)
"$cli" compare --config "$config" --no-plots -j 2 --out "$work/clean" > "$work/clean.log" 2>&1 ||
  { echo "uninterrupted compare failed:"; cat "$work/clean.log"; exit 1; }
# Kill moments: uniform in (0, 0.4 T) after each start, T the uninterrupted
# run's wall time (a restart resumes, so later starts have less left to do).
span=$(( ($(date +%s%N) - t0) / 100000000 * 4 / 10 ))  # deciseconds
[ "$span" -ge 2 ] || span=2
echo "uninterrupted: $((span * 10 / 4)) ds; kills 1..$span ds after each start"

attempt=0
killed=0
while :; do
  attempt=$((attempt + 1))
  if [ "$attempt" -gt $((kills + 20)) ]; then echo "compare did not finish after $attempt starts"; exit 1; fi
  setsid "$cli" compare --config "$config" --no-plots -j 2 --out "$work/chaos" >> "$work/chaos.log" 2>&1 &
  pid=$!
  if [ "$killed" -lt "$kills" ]; then
    ds=$((1 + RANDOM % span))
    delay=$(printf '%d.%d' $((ds / 10)) $((ds % 10)))
    sleep "$delay"
    if kill -0 "$pid" 2>/dev/null; then
      kill -KILL -- "-$pid" 2>/dev/null
      wait "$pid" 2>/dev/null
      killed=$((killed + 1))
      echo "start $attempt: killed after ${delay}s"
      continue
    fi
  fi
  wait "$pid"
  rc=$?
  if [ "$rc" -ne 0 ]; then echo "compare exited $rc after $killed kills:"; tail -20 "$work/chaos.log"; exit 1; fi
  break
done
echo "finished after $killed kills ($attempt starts)"

status=0
cd "$work/clean" || exit 1
list() {
  find . -type f \( -name '*.csv' -o -name '*.yaml' -o -name 'checkpoint.txt' -o -name experiment.txt \) \
    ! -name walltime.csv ! -path './logs/*' | sort
}
files=$(list)
[ -n "$files" ] || { echo "no result files"; exit 1; }
n=0
for f in $files; do
  n=$((n + 1))
  # The results directory's own path appears in config.yaml (run.config, inputs.learner.path).
  if ! cmp -s <(sed "s|$work/clean|OUT|g" "$f") <(sed "s|$work/chaos|OUT|g" "$work/chaos/$f"); then
    echo "differs: $f"
    status=1
  fi
done
other=$(cd "$work/chaos" && list)
[ "$other" = "$files" ] || { echo "the file lists differ"; status=1; }
echo "compared $n files: $([ $status -eq 0 ] && echo identical || echo DIFFERENT)"
exit $status
