# Third pilot for three_blocks (issue 28), after the follow-up
# (docs/results/benchmark_three_blocks: contents-uniform 0.21 over seeds
# 3001-3005; in its failing seeds training drew no successful third put from
# exploration: 0 explored positives at yellow_in_drawer, against 17 in the
# seeds that learned it). Selection seeds 901-902, selection scenes (seed_base
# 3000000000, 50 scenes). Question: does exploring the low level in half the
# skill calls (low_level.epsilon 0.5, the best-known value on the drawer
# task with the object frame; the benchmark's variants have 0.15) make the
# third put found on every seed?
#
#   build/bin/skillseq compare --config docs/results/benchmark_pilot/contents_epsilon.yaml -j 2 --out docs/results/benchmark_pilot/contents_epsilon
learner: ../../../data/experiments/learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [901, 902]
eval: {episodes: 50, seed_base: 3000000000}
jobs: 2
methods:
  - name: contents-uniform-eps05
    method: improved
    learner: {low_level: {epsilon: 0.5, parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
