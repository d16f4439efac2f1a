#!/bin/bash
# tolerance curves, new then old, each skill
for s in grasp pull push put; do
  SKILLSEQ_DATA=/work/main/data /usr/bin/time -f "new $s %e s" /work/main/build/bin/skillseq tolerance --skill $s --episodes 30 --json > tol_new_$s.json 2>> tol.log
  SKILLSEQ_DATA=/work/baseline/data /usr/bin/time -f "old $s %e s" /work/baseline/skillseq tolerance --skill $s --episodes 30 --json > tol_old_$s.json 2>> tol.log
done
echo done >> tol.log
