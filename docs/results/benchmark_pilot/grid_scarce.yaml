# Ninth pilot for three_blocks (issue 28): selection seeds 901-904,
# selection scenes (seed_base 3000000000, 50 scenes). Declared before its
# first run.
# What the eighth pilot (grid.yaml) showed: with Put's grid head,
# contents-uniform-outcomes-grid either learns the third put early (901: 0.78,
# 903: 0.88) or not at all (902: 0.30, 904: 0.12); the mean does not move
# (0.52 against 0.51). On 904 (`skillseq inspect`, the oracle's walk) the
# grid gives all three puts the drawer's centre cell: the second put still
# goes in there (the second block tumbles off the first), the third does not;
# that run has 13 theta-explored samples of yellow_in_drawer, the two that
# learned it 20 and 24.
# Question: once the grid can hold several spots, does exploring harder while
# the third put is scarce (low_level.scarce_samples 200, scarce_epsilon 0.9;
# the fourth pilot tried it without the grid and without skills_outcomes:
# 0.00, 0.58) get every seed the third put?
# Control: contents-uniform-outcomes-grid in grid/ (same seeds and scenes).
#
#   build/bin/skillseq compare --config docs/results/benchmark_pilot/grid_scarce.yaml -j 2 --out docs/results/benchmark_pilot/grid_scarce
learner: ../../../data/experiments/learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [901, 902, 903, 904]
eval: {episodes: 50, seed_base: 3000000000}
jobs: 2
methods:
  - name: contents-uniform-outcomes-grid-scarce200
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {scarce_samples: 200, scarce_epsilon: 0.9, parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents, grid_skills: [put]}}
