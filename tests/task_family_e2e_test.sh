#!/bin/bash
# A task written as one YAML file in a temporary directory, with only existing
# predicates and no C++: compare trains two methods on it and aggregates them
# (figures and summary sized to its three stages), eval runs the trained
# policy, record writes an episode of it and viewer builds the page.
# Usage: task_family_e2e_test.sh SKILLSEQ_BINARY SOURCE_DIR WORK_DIR
set -eu
exe=${1:?skillseq binary}
src=${2:?source dir}
work=${3:?work dir}
rm -rf "$work" && mkdir -p "$work"
cd "$work"
fail() { echo "task_family_e2e_test: $*"; exit 1; }

cat > red_away.yaml <<YAML
base: $src/data/task.yaml
description: the drawer starts open; put the red block in, close it
objects:
  drawers:
    - {name: box, front_x: [0.74, 0.80], y: [-0.56, -0.48]}
  blocks:
    - {name: red, colour: red, x: [0.47, 0.53], y: [-0.22, -0.12]}
    - {name: blue, colour: blue, x: [0.59, 0.65], y: [-0.10, -0.02]}
init: [open(box)]
goal:
  - {name: red_grasped, when: [holding(red)], reward: 50}
  - {name: red_in, when: ["in(red, box)"], reward: 70}
  - {name: closed, when: ["in(red, box)", closed(box)], reward: 100}
skills: [grasp:red, grasp:blue, put:box, push:box]
env: {max_steps: 6}
YAML
cat > learner.yaml <<YAML
environment: {task: red_away.yaml}
low_level: {input: target, parameter_frame: object, input_bounds: randomization, exploration: gaussian, steps_per_update: 40}
YAML
cat > exp.yaml <<YAML
learner: learner.yaml
steps: 120
seeds: [1]
eval: {every: 60, episodes: 4}
methods: [improved, random]
YAML

"$exe" oracle --task red_away.yaml --episodes 3 > oracle.txt || fail "oracle failed"
grep -q "stage success   1: 1.000  2: 1.000  3: 1.000" oracle.txt || fail "the expert does not finish the task: $(cat oracle.txt)"
"$exe" compare --config exp.yaml -j 2 --out results --no-plots > compare.txt 2>&1 || { cat compare.txt; fail "compare failed"; }
head -1 results/runs/improved/seed1/eval.csv | grep -qx "env_steps,episode,success_1,success_2,success_3,mean_return,mean_steps" \
  || fail "eval.csv header: $(head -1 results/runs/improved/seed1/eval.csv)"
grep -q "| variant | method | seeds | stage 1 | stage 2 | stage 3 | mean return |" results/summary.md \
  || fail "summary.md has no three-stage table"
grep -q "stage 4" results/summary.md && fail "summary.md speaks of a stage 4"
grep -q "^verdict: .*stage" compare.txt || fail "no verdict line"
[ "$(grep -c "Stage [0-9] success" results/figures/fig5.gp)" -eq 3 ] || fail "fig5.gp has not three stage panels"
"$exe" eval results/runs/improved/seed1 --episodes 2 > eval.txt || fail "eval failed"
grep -q "  stage success   1: .*  3: " eval.txt && ! grep -q " 4: " eval.txt || fail "eval does not print three stages: $(cat eval.txt)"
"$exe" record --policy results/runs/improved/seed1 --seed 5 --out episode.json > record.txt 2>&1 || { cat record.txt; fail "record failed"; }
grep -q '"blue"' episode.json || fail "the episode file does not name the blue block"
"$exe" viewer episode.json --out episode.html > viewer.txt 2>&1 || { cat viewer.txt; fail "viewer failed"; }
[ -s episode.html ] || fail "no viewer page"
# A learner config may name a shipped task instead of a file.
printf 'environment: {task: stack_blocks}\n' > named.yaml
"$exe" train --config named.yaml --method random --seed 1 --steps 6 --out named_run --quiet > named.txt 2>&1 \
  || { cat named.txt; fail "train on a shipped task's name failed"; }
grep -q "stack_blocks.yaml" named_run/config.yaml || fail "the named task's file is not in the run's config.yaml"

# An experiment mixing tasks of different stage counts is refused before any run.
cat > mixed.yaml <<YAML
learner: learner.yaml
steps: 60
seeds: [1]
methods:
  - improved
  - name: stacking
    method: improved
    learner: {environment: {task: stack_blocks}}
YAML
if "$exe" compare --config mixed.yaml --out mixed_results > mixed.txt 2>&1; then fail "compare ran a mixed-stage experiment"; fi
grep -q "mixed.yaml:.*'stacking': its task has 2 stages, variant 'improved''s 3" mixed.txt || fail "mixed experiment: $(cat mixed.txt)"
[ ! -e mixed_results/runs ] || fail "the mixed experiment started runs"
echo "task_family_e2e_test: a three-stage task from $work/red_away.yaml trained, aggregated, evaluated, recorded and viewed"
