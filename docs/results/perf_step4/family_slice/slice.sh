#!/bin/bash
# Timing slice of benchmark.yaml: two_blocks and three_blocks, improved-best and ppo, seed 3001;
# the build of 06e7d5e (the committed runs' physics) and the new build, one build at a time at -j 2.
set -u
cd /work/ps4
rm -rf slice_old slice_new
/usr/bin/time -f "slice_old wall %e s user %U s" env SKILLSEQ_DATA=/work/data_06e/data /work/bin_main compare --config /work/data_06e/data/experiments/slice.yaml -j 2 --out /work/ps4/slice_old --no-plots > slice_old.out 2> slice_old.err
tail -1 slice_old.err
/usr/bin/time -f "slice_new wall %e s user %U s" env SKILLSEQ_DATA=/work/ps4/new2/data /work/bin_memo compare --config /work/ps4/new2/data/experiments/slice.yaml -j 2 --out /work/ps4/slice_new --no-plots > slice_new.out 2> slice_new.err
tail -1 slice_new.err
for t in two_blocks three_blocks; do for v in improved-best ppo; do
  cmp -s slice_old/$t/runs/$v/seed3001/episodes.csv /work/main/docs/results/benchmark/$t/runs/$v/seed3001/episodes.csv && echo "$t $v: 06e7d5e rerun equals the committed episodes.csv"
  grep wall_seconds slice_old/$t/runs/$v/seed3001.done slice_new/$t/runs/$v/seed3001.done
done; done
