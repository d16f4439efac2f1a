# The benchmark's improved-best at seeds 4001-4005 on the ten tasks besides
# three_blocks (issue 28), declared here before its first run; its runs go to
# docs/results/benchmark_control_4001/.
#
#   build/bin/skillseq compare --config data/experiments/benchmark_control_4001.yaml -j 2 --out docs/results/benchmark_control_4001
#
# Why: the outcome-marked family study (benchmark_outcomes_family.yaml,
# improved-best with high_level.state skills_outcomes at seeds 4001-4005)
# came out lower than the benchmark's improved-best (seeds 3001-3005) on
# sort_by_colour, stack_blocks, two_blocks and drawer_to_drawer, each through
# one or two seeds. The two sets of seeds differ, so that comparison cannot
# tell the state from the seeds. This study is its control at equal seeds;
# three_blocks' control at 4001-4005 is benchmark_outcomes.yaml's
# improved-best and is not run again.
#
# Design, fixed before any run:
# - Tasks: the ten shipped tasks other than three_blocks; benchmark.yaml's
#   budget rule (2 000 env steps per skill of the expert's plan), evaluation
#   (100 scenes from 5000000000, 5 points) and improved-best (its learner
#   line unchanged); training seeds 4001-4005 (as benchmark_outcomes_family).
# - Reported: per task, final-stage success with 95 % t-intervals over the 5
#   seeds; the paired difference to benchmark_outcomes_family's
#   improved-best-outcomes at each seed, with its t-interval (exploratory, no
#   verdict per task); improved-best's family mean at 4001-4005 over all 11
#   tasks (three_blocks from benchmark_outcomes) beside the benchmark's at
#   3001-3005.
# - One test at alpha 0.05: H1, skills_outcomes lowers the mean over these
#   ten tasks: the one-sided exact sign-flip test over the 5 per-seed
#   differences (improved-best minus improved-best-outcomes, each the mean over
#   the ten tasks at that seed); the smallest p is 1/32, so it holds only if
#   improved-best is ahead at every seed.
# - Expected: no systematic loss (the state only adds outcome marks to the
#   history; on tasks without failed-but-recoverable steps it should cost
#   only the larger Q table), so H1 not to hold.
learner: learner.yaml
tasks: [block_in_open_drawer, block_out_of_drawer, close_drawer, drawer_block, drawer_to_drawer, open_drawer, sort_by_colour, stack_blocks, two_blocks, two_blocks_blue_first]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [4001, 4002, 4003, 4004, 4005]
eval: {episodes: 100, seed_base: 5000000000}
jobs: 2
methods:
  - name: improved-best
    method: improved
    learner: {low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target}}
