#!/bin/bash
# Every method of the family benchmark on every shipped task, at a tiny budget:
# data/experiments/benchmark.yaml with 25 env steps per skill, one seed and one
# 3-scene evaluation. Every run must finish and the family summary hold one row
# per (task, method): a method that cannot run on some task (as the object
# frame on a table region once could not) fails here, not hours into the study.
# Usage: family_smoke_test.sh SKILLSEQ SOURCE_DIR WORK_DIR
set -eu
exe=${1:?skillseq binary}
src=${2:?source dir}
work=${3:?work dir}
rm -rf "$work" && mkdir -p "$work"
sed -e 's/^budget:.*/budget: {steps_per_plan_skill: 25, evaluations: 1}/' -e 's/^seeds:.*/seeds: [1]/' \
    -e 's/^eval:.*/eval: {episodes: 3, seed_base: 3000000000}/' -e "s#^learner: learner.yaml#learner: $src/data/experiments/learner.yaml#" \
    "$src/data/experiments/benchmark.yaml" > "$work/smoke.yaml"
grep -q 'steps_per_plan_skill: 25' "$work/smoke.yaml" || { echo "family smoke: benchmark.yaml has no budget: line to shrink"; exit 1; }
"$exe" compare --config "$work/smoke.yaml" -j 2 --no-plots --out "$work/out" > "$work/compare.log" 2>&1 \
  || { echo "family smoke: compare failed:"; grep -v 'runs done' "$work/compare.log" | tail -20; exit 1; }
tasks=$("$exe" tasks --episodes 0 --json | /usr/bin/python3 -c 'import json,sys; print(len(json.load(sys.stdin)["tasks"]))')
methods=$(grep -c '^  - ' "$work/smoke.yaml")
rows=$(($(wc -l < "$work/out/family.csv") - 1))
[ "$rows" -eq $((tasks * methods)) ] || { echo "family smoke: family.csv has $rows rows, expected $tasks tasks x $methods methods"; exit 1; }
echo "family smoke: $methods methods x $tasks tasks ran and summarized"
