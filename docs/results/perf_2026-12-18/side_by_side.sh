#!/bin/bash
# Side-by-side speed measurements: today's build (e25591f, /work/baseline) and the new one.
set -u
NEW=/work/main/build/bin/skillseq
OLD=/work/baseline/skillseq
OUT=/work/bench_runs
run() { # name data bin args...
  local name=$1 data=$2 bin=$3; shift 3
  /usr/bin/time -f "$name wall %e s user %U s" env SKILLSEQ_DATA=$data $bin "$@" > $OUT/$name.out 2> $OUT/$name.err
  tail -1 $OUT/$name.err
}
for i in 1 2 3; do
  run sim_new_$i /work/main/data $NEW sim --seed 7 --steps 5000 --json; grep -o '"steps_per_s": [0-9.]*' $OUT/sim_new_$i.out
  run sim_old_$i /work/baseline/data $OLD sim --seed 7 --steps 5000 --json; grep -o '"steps_per_s": [0-9.]*' $OUT/sim_old_$i.out
done
run oracle_new /work/main/data $NEW oracle --episodes 100 --seed 1; tail -4 $OUT/oracle_new.out
run oracle_old /work/baseline/data $OLD oracle --episodes 100 --seed 1; tail -4 $OUT/oracle_old.out
rm -rf $OUT/train_new $OUT/train_old
run train_new /work/main/data $NEW train --method traditional --seed 1 --steps 3000 --out $OUT/train_new; grep "steps in" $OUT/train_new.err
run train_old /work/baseline/data $OLD train --method traditional --seed 1 --steps 3000 --out $OUT/train_old; grep "steps in" $OUT/train_old.err
