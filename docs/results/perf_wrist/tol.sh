#!/bin/bash
# tolerance of every skill for data dirs given as NAME=DIR
cd /work/main
for nd in "$@"; do n=${nd%%=*}; d=${nd#*=}
  for s in pull grasp push put; do
    SKILLSEQ_DATA=$d build/bin/skillseq tolerance --skill $s --episodes 30 --json > /work/tol/$n-$s.json
  done
done
