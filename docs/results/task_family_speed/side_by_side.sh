#!/bin/bash
# Issue 24's speed check: drawer_block's median skill time and training env
# steps per second on main now (A) against main before the task family
# (B: a9172b8, the binary of the confirmatory study), alternating A B A B on the
# idle machine (farm-bench pairs the runs). Writes every output beside itself.
# Usage: side_by_side.sh NEW_SKILLSEQ OLD_SKILLSEQ OLD_DATA_DIR
set -eu
new=${1:?new skillseq}
old=${2:?old skillseq}
old_data=${3:?data dir of the old binary}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
cd "$work"
# The expert: 40 episodes of the paper's task, median skill time from its own report.
farm-bench -n 5 --timeout 900 --vs "sh -c 'SKILLSEQ_DATA=$old_data exec $old oracle --episodes 40 --json >> $work/oracle_old.jsonl'" \
  -- sh -c "exec $new oracle --episodes 40 --json >> $work/oracle_new.jsonl" > "$here/oracle_farm_bench.txt" 2>&1
# One training process: 1 500 steps of traditional from seed 1 (a fresh directory each run).
farm-bench -n 5 --timeout 1800 \
  --vs "sh -c 'rm -rf $work/o && SKILLSEQ_DATA=$old_data exec $old train --method traditional --seed 1 --steps 1500 --out $work/o --quiet >> $work/train_old.txt'" \
  -- sh -c "rm -rf $work/n && exec $new train --method traditional --seed 1 --steps 1500 --out $work/n --quiet >> $work/train_new.txt" \
  > "$here/train_farm_bench.txt" 2>&1
cp "$work"/oracle_old.jsonl "$work"/oracle_new.jsonl "$work"/train_old.txt "$work"/train_new.txt "$here/"
cmp "$work/o/episodes.csv" "$work/n/episodes.csv" && echo "episodes.csv identical" > "$here/train_identical.txt"
