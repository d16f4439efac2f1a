#!/bin/bash
# The SB3-vs-PPO study, from the repository root after `make build` (one core,
# one run at a time): the project's PPO through `skillseq compare`, then
# stable-baselines3's PPO through python/examples/sb3_ppo.py, both 10 000 env
# steps at seeds 1-5, greedy evaluation on the 50 scenes 1e9 .. 1e9+49 every
# 2 000 steps; then summarize.py. Usage: docs/results/sb3_vs_ppo/run.sh [OUT]
# SKILLSEQ_BIN and SKILLSEQ_PYTHONPATH may point at a copy of build/bin/skillseq
# and build/python (so a rebuild meanwhile does not change the binary mid-study).
set -euo pipefail
out=${1:-results/sb3_vs_ppo}
here=docs/results/sb3_vs_ppo
bin=${SKILLSEQ_BIN:-build/bin/skillseq}
pypath=${SKILLSEQ_PYTHONPATH:-build/python}
mkdir -p "$out"
start=$(date +%s)
"$bin" compare --config "$here/ppo.yaml" -j 1 --no-plots --out "$out/ppo"
echo "ppo: $(( $(date +%s) - start )) s"
for seed in 1 2 3 4 5; do
  t0=$(date +%s)
  PYTHONPATH=$pypath .venv/bin/python python/examples/sb3_ppo.py --seed "$seed" --steps 10000 \
    --eval-every 2000 --eval-episodes 50 --out "$out/sb3/seed$seed"
  echo "sb3 seed $seed: $(( $(date +%s) - t0 )) s"
done
.venv/bin/python "$here/summarize.py" "$out"
echo "total: $(( $(date +%s) - start )) s"
