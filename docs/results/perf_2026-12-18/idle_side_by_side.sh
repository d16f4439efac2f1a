#!/bin/bash
# Idle-machine measurements, alternating old/new one process at a time.
set -u
NEW=/work/main/build/bin/skillseq
OLD=/work/baseline/skillseq
OUT=/work/bench_idle/final
mkdir -p $OUT
run() { # name data bin args...
  local name=$1 data=$2 bin=$3; shift 3
  /usr/bin/time -f "$name wall %e s user %U s" env SKILLSEQ_DATA=$data $bin "$@" > $OUT/$name.out 2> $OUT/$name.err
  tail -1 $OUT/$name.err
}
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for i in 1 2 3; do
  run sim_new_$i /work/main/data $NEW sim --seed 7 --steps 5000 --json; grep -o '"steps_per_s": [0-9.]*' $OUT/sim_new_$i.out
  run sim_old_$i /work/baseline/data $OLD sim --seed 7 --steps 5000 --json; grep -o '"steps_per_s": [0-9.]*' $OUT/sim_old_$i.out
done
for i in 1 2; do
  run oracle_new_$i /work/main/data $NEW oracle --episodes 100 --seed 1; tail -4 $OUT/oracle_new_$i.out
  run oracle_old_$i /work/baseline/data $OLD oracle --episodes 100 --seed 1; tail -4 $OUT/oracle_old_$i.out
done
for i in 1 2 3; do
  rm -rf $OUT/train_new_$i.d $OUT/train_old_$i.d
  run train_new_$i /work/main/data $NEW train --method traditional --seed 1 --steps 3000 --out $OUT/train_new_$i.d
  run train_old_$i /work/baseline/data $OLD train --method traditional --seed 1 --steps 3000 --out $OUT/train_old_$i.d
  cmp -s $OUT/train_new_$i.d/episodes.csv $OUT/train_new_1.d/episodes.csv && echo "train_new_$i episodes.csv equal to run 1"
done
cd /work/main/build/python && PYTHONPATH=/work/main/build/python SKILLSEQ_REPLAY=/work/main/build/bin/skillseq_replay \
  /usr/bin/python3 /work/main/python/examples/overhead.py --episodes 10 --vector-steps 80 --repeat 3
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
