#!/bin/bash
# Issue 25's measurements: the new build against main at 5d49059, side by side
# in one sitting, alternating one process at a time, on an otherwise idle
# machine (any other process under /work/wt* is stopped with SIGSTOP for the
# duration and continued at the end).
# Usage: idle_side_by_side.sh NEW_BIN NEW_DATA OLD_BIN OLD_DATA OUT
set -u
NEW=$1; NEWD=$2; OLD=$3; OLDD=$4; OUT=$5
HERE=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$OUT"

stopped=()
for d in /proc/[0-9]*; do
  cwd=$(readlink "$d/cwd" 2>/dev/null) || continue
  case "$cwd" in /work/wt*) pid=${d#/proc/}; kill -STOP "$pid" 2>/dev/null && stopped+=("$pid") ;; esac
done
trap 'for p in "${stopped[@]}"; do kill -CONT "$p" 2>/dev/null; done' EXIT
echo "stopped ${#stopped[@]} other processes; load before: $(cut -d' ' -f1-3 /proc/loadavg)"

run() {  # name data bin args...
  local name=$1 data=$2 bin=$3; shift 3
  /usr/bin/time -f "$name wall %e s user %U s" env SKILLSEQ_DATA="$data" "$bin" "$@" > "$OUT/$name.out" 2> "$OUT/$name.err"
  tail -1 "$OUT/$name.err"
}
# The claims-style run: one variant of claims/best_lowexp.yaml, seed 1, 10 000
# steps, 50-scene evaluations every 500 steps; each build reads its own data/.
claims_config() {  # data dir -> config path
  local c="$OUT/claims_run_$(basename "$(dirname "$1")").yaml"
  sed "s#@LEARNER@#$1/experiments/learner.yaml#" "$HERE/claims_run.yaml.in" > "$c"
  echo "$c"
}
NEWC=$(claims_config "$NEWD"); OLDC=$(claims_config "$OLDD")

for i in 1 2 3; do
  run sim_new_$i "$NEWD" "$NEW" sim --seed 7 --steps 5000 --json; grep -o '"steps_per_s": [0-9.]*' "$OUT/sim_new_$i.out"
  run sim_old_$i "$OLDD" "$OLD" sim --seed 7 --steps 5000 --json; grep -o '"steps_per_s": [0-9.]*' "$OUT/sim_old_$i.out"
done
for i in 1 2 3; do
  run oracle_new_$i "$NEWD" "$NEW" oracle --episodes 100 --seed 1; tail -6 "$OUT/oracle_new_$i.out"
  run oracle_old_$i "$OLDD" "$OLD" oracle --episodes 100 --seed 1; tail -6 "$OUT/oracle_old_$i.out"
done
for i in 1 2 3; do
  rm -rf "$OUT/train_new_$i.d" "$OUT/train_old_$i.d"
  run train_new_$i "$NEWD" "$NEW" train --method traditional --seed 1 --steps 3000 --out "$OUT/train_new_$i.d"
  run train_old_$i "$OLDD" "$OLD" train --method traditional --seed 1 --steps 3000 --out "$OUT/train_old_$i.d"
  cmp -s "$OUT/train_new_$i.d/episodes.csv" "$OUT/train_new_1.d/episodes.csv" && echo "train_new_$i episodes.csv equal to run 1"
done
for i in 1 2; do
  rm -rf "$OUT/claims_new_$i.d" "$OUT/claims_old_$i.d"
  run claims_new_$i "$NEWD" "$NEW" compare --config "$NEWC" -j 1 --out "$OUT/claims_new_$i.d"
  tail -1 "$OUT/claims_new_$i.d/runs/improved-best-lowexp0.5/seed1/eval.csv"
  run claims_old_$i "$OLDD" "$OLD" compare --config "$OLDC" -j 1 --out "$OUT/claims_old_$i.d"
  tail -1 "$OUT/claims_old_$i.d/runs/improved-best-lowexp0.5/seed1/eval.csv"
done
cmp -s "$OUT/claims_new_1.d/runs/improved-best-lowexp0.5/seed1/episodes.csv" \
       "$OUT/claims_new_2.d/runs/improved-best-lowexp0.5/seed1/episodes.csv" && echo "claims_new episodes.csv equal in both runs"
rm -rf "$OUT/j1" "$OUT/j2"
run jscale_j1 "$NEWD" "$NEW" compare --config "$HERE/jscale.yaml" -j 1 --out "$OUT/j1" --no-plots
run jscale_j2 "$NEWD" "$NEW" compare --config "$HERE/jscale.yaml" -j 2 --out "$OUT/j2" --no-plots
for s in 1 2 3 4; do
  cmp -s "$OUT/j1/runs/traditional/seed$s/episodes.csv" "$OUT/j2/runs/traditional/seed$s/episodes.csv" &&
    echo "seed $s episodes.csv equal at -j 1 and -j 2"
done
rm -rf "$OUT/paper"
run paper_j2 "$NEWD" "$NEW" compare --config "$NEWD/experiments/paper.yaml" -j 2 --out "$OUT/paper" --no-plots
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
