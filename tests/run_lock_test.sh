#!/bin/bash
# One run, one process (learning/run_lock.h) as schedulers and users meet it:
# two `compare` on one results directory at once, and one job list run twice by
# GNU parallel at once: no error, every run trained by exactly one process (one
# "steps in" line in its log), and the files equal a single compare's. Then a
# live holder (a second train skips with one line, exit 75; --wait waits), a
# killed holder (its lock is taken over, saying so), and a run's config.yaml
# given to `train --config`.
# Usage: run_lock_test.sh SKILLSEQ_CLI SOURCE_DIR WORK_DIR
set -euo pipefail
cli=${1:?skillseq binary}; src=${2:?source dir}; work=${3:?work dir}
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)
cd "$work"
fail() { echo "run_lock_test: FAIL: $*"; exit 1; }

cat > study.yaml <<YAML
learner: $src/data/experiments/learner.yaml
steps: 60
seeds: [1, 2]
eval: {every: 30, episodes: 2}
jobs: 2
methods: [improved, traditional]
YAML
runs="improved/seed1 improved/seed2 traditional/seed1 traditional/seed2"
"$cli" compare --config study.yaml -j 2 --no-plots --out ref > ref.log 2>&1 || fail "the reference compare failed"

# Every run of OUT trained once and equal to the reference's.
check_out() {
  local out=$1 what=$2
  for r in $runs; do
    local log="$out/logs/${r%/*}_${r#*/}.log"
    local n
    n=$(grep -c '^train .* steps in ' "$log" || true)
    [ "$n" -eq 1 ] || fail "$what: $r was trained by $n processes (log $log)"
    [ -e "$out/runs/$r.done" ] || fail "$what: $r has no marker"
    [ ! -e "$out/runs/$r/run.lock" ] || fail "$what: $r left its run.lock"
    for f in episodes.csv eval.csv sources.csv checkpoint.txt; do
      cmp -s "ref/runs/$r/$f" "$out/runs/$r/$f" || fail "$what: $r/$f differs from a single compare's"
    done
  done
  cmp -s ref/summary.csv "$out/summary.csv" || fail "$what: summary.csv differs from a single compare's"
  ls "$out"/runs/*/*.tmp* "$out"/runs/*/*/*.tmp* 2>/dev/null && fail "$what: temporary files left"
  return 0
}

# 1. Two compares on one directory at once.
"$cli" compare --config study.yaml -j 2 --no-plots --out two > a.log 2>&1 & pa=$!
"$cli" compare --config study.yaml -j 2 --no-plots --out two > b.log 2>&1 & pb=$!
wait "$pa" || fail "compare A failed: $(cat a.log)"
wait "$pb" || fail "compare B failed: $(cat b.log)"
! grep -iE 'error|cannot rename' a.log b.log || fail "the compares reported errors"
skips=$(cat a.log b.log | grep -c 'skipped: another process holds it' || true)
[ "$skips" -ge 1 ] || fail "the two compares never met on a run (nothing tested)"
check_out two "two compares"
echo "run_lock_test: two compares at once: $skips run(s) skipped by one for the other; files equal one compare's"

# 2. One job list run twice by GNU parallel at once, then aggregate.
"$cli" sweep --config study.yaml --out par --emit-jobs jobs.txt 2> sweep.log
parallel -j 2 < jobs.txt > p1.log 2>&1 & p1=$!
parallel -j 2 < jobs.txt > p2.log 2>&1 & p2=$!
wait "$p1" || fail "parallel 1 failed: $(cat p1.log)"
wait "$p2" || fail "parallel 2 failed: $(cat p2.log)"
skips=$(cat p1.log p2.log | grep -c '^skipped: .* is held by another process' || true)
[ "$skips" -ge 1 ] || fail "the two parallels never met on a run (nothing tested)"
"$cli" aggregate --no-plots par > agg.log 2>&1 || fail "aggregate failed: $(cat agg.log)"
check_out par "two parallels"
echo "run_lock_test: one job list twice by GNU parallel: $skips job(s) skipped; files equal one compare's"

# 3. A live holder: skipped with one line naming it (exit 75); --wait waits, then finds the run finished.
train=("$cli" train --config "$src/data/experiments/learner.yaml" --method improved --seed 3 --steps 200 --quiet)
"${train[@]}" --out live > live.log 2>&1 & holder=$!
for _ in $(seq 300); do [ -s live/run.lock ] && break; sleep 0.05; done
[ -s live/run.lock ] || fail "train made no run.lock"
set +e
"$cli" train --resume --quiet --out live > second.log 2>&1
rc=$?
set -e
[ "$rc" -eq 75 ] || fail "a second train on a held run exited $rc, not 75: $(cat second.log)"
[ "$(wc -l < second.log)" -eq 1 ] || fail "the skip is not one line: $(cat second.log)"
grep -q "skipped: .*live is taken by pid $holder on host $(hostname)" second.log || fail "unclear skip: $(cat second.log)"
"$cli" train --resume --wait --quiet --out live > waited.log 2>&1 || fail "train --wait failed: $(cat waited.log)"
wait "$holder" || fail "the holder failed: $(cat live.log)"
grep -q 'already finished' waited.log || fail "train --wait did not find the run finished: $(cat waited.log)"
echo "run_lock_test: a held run: '$(cat second.log)'"

# 4. A killed holder: the next train takes its lock over, says so, and ends the run as if never killed.
"${train[@]}" --out dead > dead.log 2>&1 & victim=$!
for _ in $(seq 600); do [ -f dead/checkpoint.txt ] && break; sleep 0.05; done
[ -f dead/checkpoint.txt ] || fail "the run to kill wrote no checkpoint"
kill -9 "$victim"
wait "$victim" 2>/dev/null || true
grep -q "^$victim " dead/run.lock || fail "the killed train's lock does not name it"
"$cli" train --resume --quiet --out dead > takeover.log 2>&1 || fail "train after a kill failed: $(cat takeover.log)"
grep -q "took over .*dead/run.lock from pid $victim on host $(hostname) .*(that process is gone)" takeover.log \
  || fail "the takeover was not reported: $(cat takeover.log)"
for f in episodes.csv eval.csv sources.csv checkpoint.txt; do
  cmp -s live/$f dead/$f || fail "the run resumed after a kill differs from an unkilled one ($f)"
done
echo "run_lock_test: a killed holder: '$(grep 'took over' takeover.log)'"

# 5. A run's resolved config.yaml is a learner config for train --config: the same run again.
"$cli" train --config ref/runs/traditional/seed2/config.yaml --seed 2 --steps 60 --quiet --out fromrun > fromrun.log 2>&1 \
  || fail "train --config RUN/config.yaml failed: $(cat fromrun.log)"
for f in episodes.csv eval.csv sources.csv; do
  cmp -s ref/runs/traditional/seed2/$f fromrun/$f || fail "train --config RUN/config.yaml: $f differs from the run's"
done
echo "run_lock_test: train --config RUN/config.yaml reran the run byte for byte"
