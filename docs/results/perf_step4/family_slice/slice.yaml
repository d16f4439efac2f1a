# Timing slice of benchmark.yaml (issue 25/28 note): two tasks, two methods, seed 3001.
# The family benchmark (issue 28): every method on every shipped task.
# Declared here before its first run; what it reports is docs/results/benchmark/family.md.
#
#   build/bin/skillseq compare --config data/experiments/benchmark.yaml -j 2 --out docs/results/benchmark
#
# Design, fixed before any run:
# - Tasks: all eleven shipped tasks (`skillseq tasks`), expert sequences of 1 to 8 skills.
# - Budget rule: 2 000 env steps per skill of the task's expert sequence (the
#   drawer task: 8 000; three_blocks and sort_by_colour: 16 000), greedy
#   evaluations on 100 scenes at 5 evenly spaced points, the last at the end.
# - Seeds 3001-3005 and evaluation scenes from 5000000000: never used to choose
#   anything. The settings were chosen on docs/results/benchmark_pilot/ (seeds
#   901-902, scenes from 3000000000): on two_blocks, at the drawer task's
#   best-known low level, input: target reached 0.89 of 50 scenes at 15 000
#   steps, input: observation 0.30; the best variant reads the target.
# - Methods: the paper's method (Algorithm 2) at the best-known low level with
#   the target as input; Algorithm 1 at the same; the paper's method at its
#   stated settings (the learner file's defaults: every object's state in);
#   PPO, task schema, random.
# - Reported: per task, final-stage success with 95 % t-intervals over the 5
#   seeds; steps to 50 % and 80 %; positive samples per stage; where each
#   method stops; the paper's claims 1 and 2 per task, exploratory.
# - Targets (issue 28): the best variant's mean final-stage success over the
#   family >= 0.90, every task >= 0.80.
# - Wall time at -j 2 on this 2-core machine: about 4 h (projected from the
#   pilot's 265 env steps/s at -j 2 with 50-scene evaluations: 2.8 M env steps);
#   the measured time goes in docs/results/benchmark/README.md.
learner: learner.yaml
tasks: [two_blocks, three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [3001]
eval: {episodes: 100, seed_base: 5000000000}
jobs: 2
methods:
  - name: improved-best
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target}}
  - {name: ppo, method: ppo}
