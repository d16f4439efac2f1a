# The family benchmark with high_level.state skills_outcomes (issue 28),
# declared here before its first run; its runs go to
# docs/results/benchmark_outcomes_family/.
#
#   build/bin/skillseq compare --config data/experiments/benchmark_outcomes_family.yaml -j 2 --out docs/results/benchmark_outcomes_family
#
# Why: on the two tasks where the benchmark's improved-best fell short
# (three_blocks 0.00; two_blocks_blue_first 0.77, seed 3005 at 0.00) its high
# level closes the drawer before the next put, because closing it knocks in a
# block that a failed put left perched, and a history of skills alone cannot
# tell a failed put from one that went in (docs/results/benchmark_pilot/
# README.md, sixth pilot; benchmark_outcomes.yaml tests the three_blocks part
# on fresh seeds). This study asks what the one-key change does over the
# whole family.
#
# Design, fixed before any run:
# - Every shipped task, benchmark.yaml's budget rule (2 000 env steps per skill
#   of the expert's plan) and evaluation (100 scenes from 5000000000, 5
#   points); training seeds 4001-4005 (not 3001-3005, whose runs showed the
#   failure this variant answers: those seeds would favour it).
# - One variant, improved-best-outcomes: benchmark.yaml's improved-best with
#   high_level.state: skills_outcomes (= benchmark_outcomes.yaml's
#   target-outcomes). Its three_blocks runs are computed again: same
#   config, seed and scenes, so their episodes.csv and eval.csv must equal
#   that study's byte for byte (a determinism check across two studies).
# - Reported: per task, final-stage success with 95 % t-intervals over the 5
#   seeds, next to benchmark.yaml's improved-best (seeds 3001-3005: different
#   seeds, so not paired); the family mean. Exploratory: no test; the
#   three_blocks comparison at equal seeds is benchmark_outcomes.yaml's.
# - Targets (issue 28): family mean >= 0.90, every task >= 0.80. Expected from
#   the pilot: three_blocks near 0.2, so not met.
learner: learner.yaml
tasks: all
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [4001, 4002, 4003, 4004, 4005]
eval: {episodes: 100, seed_base: 5000000000}
jobs: 2
methods:
  - name: improved-best-outcomes
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: gaussian, noise: 0.2, input_bounds: randomization, steps_per_update: 40, input: target}}
