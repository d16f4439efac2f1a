#!/bin/bash
# paper.yaml at seeds 1-2 with -j 2 on the new build, every /work/wt* process stopped meanwhile (as idle_side_by_side.sh).
OUT=/work/sbs/out
stopped=()
for d in /proc/[0-9]*; do
  cwd=$(readlink "$d/cwd" 2>/dev/null) || continue
  case "$cwd" in /work/wt*) pid=${d#/proc/}; kill -STOP "$pid" 2>/dev/null && stopped+=("$pid") ;; esac
done
trap 'for p in "${stopped[@]}"; do kill -CONT "$p" 2>/dev/null; done' EXIT
echo "stopped ${#stopped[@]} other processes; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
rm -rf "$OUT/paper12"
/usr/bin/time -f "paper_seeds12_j2 wall %e s user %U s" env SKILLSEQ_DATA=/work/sbs/new/data /work/sbs/new/skillseq compare \
  --config /work/sbs/new/data/experiments/paper_seeds12.yaml -j 2 --out "$OUT/paper12" --no-plots > "$OUT/paper12.out" 2> "$OUT/paper12.err"
tail -1 "$OUT/paper12.err"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
