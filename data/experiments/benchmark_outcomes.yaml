# The family benchmark's second follow-up on three_blocks (issue 28), declared
# here before its first run; its runs go to docs/results/benchmark_outcomes/.
#
#   build/bin/skillseq compare --config data/experiments/benchmark_outcomes.yaml -j 2 --out docs/results/benchmark_outcomes
#   /usr/bin/python3 docs/results/benchmark_three_blocks/analysis/paired.py --study benchmark_outcomes \
#     docs/results/benchmark_outcomes > docs/results/benchmark_outcomes/analysis/paired.md
#
# Why: on every three_blocks run that misses the third put, the high level's
# greedy choice after pull > grasp:red > put > grasp:blue > put is to move the
# drawer (push, or pull), not grasp:yellow. A second block dropped onto the
# first perches on it and closing the drawer knocks it in
# (docs/results/benchmark_pilot/perched_push.py: 15 of 16 scenes), and with
# `high_level.state: skills` the history holds only the chosen skills, so that
# case and the one where the second put went in are one state. With
# `skills_outcomes` they are two. Chosen on the sixth pilot
# (docs/results/benchmark_pilot/outcomes.yaml; selection seeds 901-904, scenes
# from 3000000000): at the benchmark's low level 0.00, 0.00, 0.00, 0.00 ->
# 0.26, 0.20, 0.08, 0.18; at contents-uniform's 0.54, 0.70, 0.46, 0.00 ->
# 0.34, 0.54, 0.64, 0.52 (final-stage success on 50 scenes).
#
# Design, fixed before any run:
# - Task three_blocks; the benchmark's budget rule (16 000 env steps) and
#   evaluation (100 scenes from 5000000000, 5 points); training seeds
#   4001-4005, never used (the benchmark and the first follow-up used
#   3001-3005, the pilots 901-904).
# - Variants: target-outcomes (benchmark.yaml's improved-best with
#   high_level.state: skills_outcomes: one key changed), contents-uniform-outcomes
#   (the first follow-up's contents-uniform with the same key), and
#   improved-best itself at the same seeds (the control).
# - Reported: final-stage success (drawer_closed) per seed, means with 95 %
#   t-intervals, paired differences to improved-best.
# - Tests, in a fixed sequence at alpha 0.05 (the second is tested only if
#   the first holds; the family-wise error stays at 0.05): H1 target-outcomes
#   above improved-best, H2 contents-uniform-outcomes above improved-best;
#   each the one-sided exact sign-flip test over the 5 paired differences
#   (it can only hold if every seed is better: the smallest p is 1/32).
# - Expected from the pilot: both above improved-best, neither near the
#   issue's per-task 0.80.
learner: learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [4001, 4002, 4003, 4004, 4005]
eval: {episodes: 100, seed_base: 5000000000}
jobs: 2
methods:
  - name: target-outcomes
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target}}
  - name: contents-uniform-outcomes
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
  - name: improved-best
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target}}
