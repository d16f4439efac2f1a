# Fourth pilot for three_blocks (issue 28): selection seeds 901-902,
# selection scenes (seed_base 3000000000, 50 scenes). The follow-up's failing
# seeds drew no successful third put from exploration, and raising epsilon
# everywhere to 0.5 did not help (contents_epsilon.yaml). Question: does
# exploring hardest only where the next stage has few samples
# (low_level.scarce_samples N, scarce_epsilon 0.9; epsilon 0.15 elsewhere)
# make the third put found on both seeds? N = 50 or 200.
#
#   build/bin/skillseq compare --config docs/results/benchmark_pilot/contents_scarce.yaml -j 2 --out docs/results/benchmark_pilot/contents_scarce
learner: ../../../data/experiments/learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [901, 902]
eval: {episodes: 50, seed_base: 3000000000}
jobs: 2
methods:
  - name: contents-uniform-scarce50
    method: improved
    learner: {low_level: {scarce_samples: 50, scarce_epsilon: 0.9, parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
  - name: contents-uniform-scarce200
    method: improved
    learner: {low_level: {scarce_samples: 200, scarce_epsilon: 0.9, parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
