# Pilot for the family benchmark (issue 28): settings are chosen here, on
# selection seeds (901-902) and selection scenes (seed_base 3000000000, 50
# scenes), never on the benchmark's own seeds or scenes. Question: at the
# best-known low level of the drawer task, does the network read the whole
# observation (input: observation, the paper's) or only the target
# (input: target), on a six-skill task?
#
#   build/bin/skillseq compare --config docs/results/benchmark_pilot/pilot.yaml -j 2 --out docs/results/benchmark_pilot/two_blocks
learner: ../../../data/experiments/learner.yaml
steps: 15000
seeds: [901, 902]
eval: {every: 3000, episodes: 50, seed_base: 3000000000}
jobs: 2
methods:
  - name: improved-best
    method: improved
    learner: {environment: {task: two_blocks}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40}}
  - name: improved-best-target
    method: improved
    learner: {environment: {task: two_blocks}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target}}
