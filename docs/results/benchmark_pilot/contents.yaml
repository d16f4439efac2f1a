# Pilot for the benchmark's follow-up on three_blocks (issue 28): settings are
# chosen here, on selection seeds (901-902) and selection scenes (seed_base
# 3000000000, 50 scenes), never on the benchmark's seeds (3001-3005) or
# scenes (from 5000000000). Question: the benchmark's best variant reads the
# target only (input: target), so three_blocks' three puts into one drawer
# read one input and aim at one spot (0.00 at seed 3001). Does reading what
# the drawer already holds (input: target_contents) fix it, on three_blocks
# (three puts) and two_blocks (two)? Same budget rule as the benchmark.
#
#   build/bin/skillseq compare --config docs/results/benchmark_pilot/contents.yaml -j 2 --out docs/results/benchmark_pilot/contents
learner: ../../../data/experiments/learner.yaml
tasks: [three_blocks, two_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [901, 902]
eval: {episodes: 50, seed_base: 3000000000}
jobs: 2
methods:
  - name: improved-target
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target}}
  - name: improved-contents
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
