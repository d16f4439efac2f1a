# Seventh pilot for three_blocks (issue 28): selection seeds 901-904,
# selection scenes (seed_base 3000000000, 50 scenes). Declared before its
# first run.
# The sixth pilot (outcomes.yaml) fixed the high level's choice after two puts
# with high_level.state skills_outcomes; what is left is the third put. At the
# benchmark's low level (input: target) every put reads the same input and the
# third lands where the first did; contents-uniform reads what the drawer
# holds but explores uniformly, which costs the earlier puts (the
# benchmark's gaussian noise 0.2 around the network's output is what the
# best-known low level uses on every other task).
# Question: with skills_outcomes, does the benchmark's low level with the
# drawer's contents as input (improved-contents: input target_contents,
# gaussian noise 0.2; 0.00 at 901-902 in contents/, where the high level
# pushed after two puts) learn the third put?
#
#   build/bin/skillseq compare --config docs/results/benchmark_pilot/outcomes_contents.yaml -j 2 --out docs/results/benchmark_pilot/outcomes_contents
learner: ../../../data/experiments/learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [901, 902, 903, 904]
eval: {episodes: 50, seed_base: 3000000000}
jobs: 2
methods:
  - name: contents-outcomes
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
