#!/bin/bash
# Issue 24's bit-identity evidence for the drawer task, on one binary:
#   run.sh BINARY DATA_DIR OUT_DIR
# DATA_DIR is the binary's own data/ (its source tree's). Writes to OUT_DIR:
# sim.json (sim --seed 7 --steps 5000), oracle.json (oracle --episodes 20
# --seed 1), train/ (train --method improved --seed 3 --steps 600), quick/
# (make run's compare of data/experiments/quick.yaml, without plots) and
# claims_cell/ (one cell of data/experiments/claims/best.yaml: its
# improved-best-shifted variant, whose task file task_shifted.yaml has no
# objects:, at seed 1 for 600 steps). compare.sh diffs two OUT_DIRs.
set -eu
exe=${1:?binary}
data=$(cd "${2:?data dir}" && pwd)
out=${3:?out dir}
mkdir -p "$out"
"$exe" sim --seed 7 --steps 5000 --json > "$out/sim.json"
"$exe" oracle --episodes 20 --seed 1 --json > "$out/oracle.json"
rm -rf "$out/train"
"$exe" train --method improved --seed 3 --steps 600 --out "$out/train" 2> "$out/train_stderr.txt"
rm -rf "$out/quick"
"$exe" compare --config "$data/experiments/quick.yaml" -j 2 --out "$out/quick" --no-plots \
  > "$out/quick_stdout.txt" 2> "$out/quick_stderr.txt"
cat > "$out/claims_cell.yaml" <<YAML
learner: $data/experiments/learner.yaml
steps: 600
seeds: [1]
eval: {every: 300, episodes: 10}
jobs: 1
methods:
  - name: improved-best-shifted
    method: improved
    learner: {environment: {task: $data/experiments/claims/task_shifted.yaml}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
YAML
rm -rf "$out/claims_cell"
"$exe" compare --config "$out/claims_cell.yaml" -j 1 --out "$out/claims_cell" --no-plots \
  > "$out/claims_stdout.txt" 2> "$out/claims_stderr.txt"
