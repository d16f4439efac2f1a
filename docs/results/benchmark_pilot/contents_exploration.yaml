# Second pilot for the benchmark's follow-up on three_blocks (issue 28), after
# contents.yaml: selection seeds 901-902, selection scenes (seed_base
# 3000000000, 50 scenes). contents.yaml showed the third put's network input
# is not the bottleneck alone: at gaussian noise 0.2 (sigma 1.4 cm in put's
# +-7 cm box) around an aim at the drawer's centre, training found 1-4
# successful third puts in ~730 tries (`skillseq inspect`: the expert's free
# spots are 6-8 cm away). Question: with input target_contents, does wider
# exploration (uniform in the box, the paper's; or gaussian noise 0.5) find
# and learn them within the benchmark's budget?
#
#   build/bin/skillseq compare --config docs/results/benchmark_pilot/contents_exploration.yaml -j 2 --out docs/results/benchmark_pilot/contents_exploration
learner: ../../../data/experiments/learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [901, 902]
eval: {episodes: 50, seed_base: 3000000000}
jobs: 2
methods:
  - name: contents-uniform
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
  - name: contents-noise05
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.5, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
