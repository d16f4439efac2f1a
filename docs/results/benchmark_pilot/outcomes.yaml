# Sixth pilot for three_blocks (issue 28): selection seeds 901-904,
# selection scenes (seed_base 3000000000, 50 scenes). Declared before its
# first run.
# What the earlier runs show (`skillseq inspect` of every three_blocks run:
# benchmark, follow-up, pilots): on every seed that misses the third put, the
# high level's greedy choice after pull > grasp:red > put > grasp:blue > put
# is push:drawer (or pull:drawer), not grasp:yellow; the seeds that learn the
# third put choose grasp:yellow there. Why: a second block dropped onto the
# first perches on it, and closing the drawer then knocks it in (16 scenes
# from 3000000000, the expert's steps with blue aimed at red's spot: the put
# fails in 15, the push that follows finishes blue_in_drawer in all 15).
# With `high_level.state: skills` a history holds the chosen skills only, so
# the Q-value of push after two puts pools the episodes where the second put
# failed (push then pays 50) with those where it went in; the push it learns
# closes the drawer before the third put.
# Question: does `high_level.state: skills_outcomes` (each remembered skill
# marked when it finished a stage: the two cases become two states) make the
# third put learned, at the benchmark's low level (input: target) and at
# contents-uniform's (the follow-up's)?
# Controls: improved-target (= the benchmark's improved-best) at 901-902 is
# in contents/, at 903-904 here; contents-uniform at 901-902 is in
# contents_exploration/, at 903-904 in contents_confirm/ (same draws: the keys
# added since are off).
#
#   build/bin/skillseq compare --config docs/results/benchmark_pilot/outcomes.yaml -j 2 --out docs/results/benchmark_pilot/outcomes
learner: ../../../data/experiments/learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [901, 902, 903, 904]
eval: {episodes: 50, seed_base: 3000000000}
jobs: 2
methods:
  - name: target-outcomes
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target}}
  - name: contents-uniform-outcomes
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
  - name: improved-target
    method: improved
    seeds: [903, 904]
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target}}
