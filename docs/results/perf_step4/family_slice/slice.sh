#!/bin/bash
# Timing slice of benchmark.yaml (slice.yaml beside this script: two_blocks and
# three_blocks, improved-best and PPO, seed 3001), one build at a time at -j 2:
# OLD, a build of 06e7d5e (the committed runs' physics) with its own data/, and
# NEW with its own; then whether OLD reproduced the committed episodes.csv.
# Usage: slice.sh OLD_BIN OLD_DATA NEW_BIN NEW_DATA OUT
# (2026-12-24: /work/bin_main /work/data_06e/data /work/bin_memo /work/ps4/new2/data /work/ps4)
set -u
OLD=$1; OLDD=$2; NEW=$3; NEWD=$4; OUT=$5
HERE=$(cd "$(dirname "$0")" && pwd)
RESULTS=$(cd "$HERE/../../benchmark" && pwd)
cp "$HERE/slice.yaml" "$OLDD/experiments/slice.yaml"  # its learner: path is relative to data/experiments
cp "$HERE/slice.yaml" "$NEWD/experiments/slice.yaml"
cd "$OUT"
rm -rf slice_old slice_new
/usr/bin/time -f "slice_old wall %e s user %U s" env SKILLSEQ_DATA="$OLDD" "$OLD" compare --config "$OLDD/experiments/slice.yaml" -j 2 --out "$OUT/slice_old" --no-plots > slice_old.out 2> slice_old.err
tail -1 slice_old.err
/usr/bin/time -f "slice_new wall %e s user %U s" env SKILLSEQ_DATA="$NEWD" "$NEW" compare --config "$NEWD/experiments/slice.yaml" -j 2 --out "$OUT/slice_new" --no-plots > slice_new.out 2> slice_new.err
tail -1 slice_new.err
for t in two_blocks three_blocks; do for v in improved-best ppo; do
  cmp -s slice_old/$t/runs/$v/seed3001/episodes.csv "$RESULTS/$t/runs/$v/seed3001/episodes.csv" && echo "$t $v: 06e7d5e rerun equals the committed episodes.csv"
  grep wall_seconds slice_old/$t/runs/$v/seed3001.done slice_new/$t/runs/$v/seed3001.done
done; done
