# The family benchmark's follow-up on three_blocks (issue 28), declared here
# before its first run; its runs go to docs/results/benchmark_three_blocks/.
#
#   build/bin/skillseq compare --config data/experiments/benchmark_three_blocks.yaml -j 2 --out docs/results/benchmark_three_blocks
#
# Why: the benchmark's best variant (benchmark.yaml's improved-best: object
# frame, gaussian noise 0.2, input: target) stopped on three_blocks before
# yellow_in_drawer in 0.95 of the scenes at seed 3001 (0.00 final). Its three
# puts into one drawer read one input (the drawer), and at noise 0.2 training
# found 1-4 successful third puts in ~730 tries (the expert's free spots are
# 6-8 cm from the centre). Chosen on the pilots (selection seeds 901-902,
# scenes from 3000000000; docs/results/benchmark_pilot/README.md): reading
# what the drawer holds alone gave 0.00 (contents.yaml); with it, uniform
# exploration in the put box gave 0.62 (0.54, 0.70), gaussian noise 0.5 0.46
# (contents_exploration.yaml).
#
# Design, fixed before any run:
# - Task three_blocks; the benchmark's budget rule (16 000 env steps), seeds
#   3001-3005 and evaluation scenes (100 from 5000000000, 5 points): fresh for
#   this variant (the pilots used 901-902 and 3000000000).
# - One variant, contents-uniform: improved-best with input: target_contents
#   and exploration: uniform (no noise), everything else as benchmark.yaml.
# - Reported: final-stage success per seed, its mean and 95 % t-interval,
#   and its paired difference to benchmark.yaml's improved-best on
#   three_blocks at the same seeds. The test: one-sided exact sign-flip over
#   the 5 paired differences, alpha 0.05 (it can only pass if every seed is
#   better). Expected from the pilot: about 0.6, so the issue's per-task
#   0.80 is not expected to be met.
learner: learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [3001, 3002, 3003, 3004, 3005]
eval: {episodes: 100, seed_base: 5000000000}
jobs: 2
methods:
  - name: contents-uniform
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
