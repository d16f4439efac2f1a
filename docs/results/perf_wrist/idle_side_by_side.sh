#!/bin/bash
# Idle-machine measurements at 735144c against e25591f, alternating one process at a time.
set -u
NEW=/work/bench_idle2/bin/skillseq; NEWD=/work/bench_idle2/data
OLD=/work/baseline/skillseq; OLDD=/work/baseline/data
OUT=/work/bench_idle2/out
mkdir -p $OUT
run() { # name data bin args...
  local name=$1 data=$2 bin=$3; shift 3
  /usr/bin/time -f "$name wall %e s user %U s" env SKILLSEQ_DATA=$data $bin "$@" > $OUT/$name.out 2> $OUT/$name.err
  tail -1 $OUT/$name.err
}
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for i in 1 2 3; do
  run sim_new_$i $NEWD $NEW sim --seed 7 --steps 5000 --json; grep -o '"steps_per_s": [0-9.]*' $OUT/sim_new_$i.out
  run sim_old_$i $OLDD $OLD sim --seed 7 --steps 5000 --json; grep -o '"steps_per_s": [0-9.]*' $OUT/sim_old_$i.out
done
for i in 1 2 3; do
  run oracle_new_$i $NEWD $NEW oracle --episodes 100 --seed 1; tail -5 $OUT/oracle_new_$i.out
  run oracle_old_$i $OLDD $OLD oracle --episodes 100 --seed 1; tail -5 $OUT/oracle_old_$i.out
done
for i in 1 2 3; do
  rm -rf $OUT/train_new_$i.d $OUT/train_old_$i.d
  run train_new_$i $NEWD $NEW train --method traditional --seed 1 --steps 3000 --out $OUT/train_new_$i.d
  run train_old_$i $OLDD $OLD train --method traditional --seed 1 --steps 3000 --out $OUT/train_old_$i.d
  cmp -s $OUT/train_new_$i.d/episodes.csv $OUT/train_new_1.d/episodes.csv && echo "train_new_$i episodes.csv equal to run 1"
done
rm -rf $OUT/j1 $OUT/j2
run jscale_j1 $NEWD $NEW compare --config $NEWD/experiments/jscale.yaml -j 1 --out $OUT/j1 --no-plots
run jscale_j2 $NEWD $NEW compare --config $NEWD/experiments/jscale.yaml -j 2 --out $OUT/j2 --no-plots
for s in 1 2 3 4; do cmp -s $OUT/j1/runs/traditional/seed$s/episodes.csv $OUT/j2/runs/traditional/seed$s/episodes.csv && echo "seed $s episodes.csv equal at -j 1 and -j 2"; done
rm -rf $OUT/paper12
run paper_seeds12_j2 $NEWD $NEW compare --config $NEWD/experiments/paper_seeds12.yaml -j 2 --out $OUT/paper12 --no-plots
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
