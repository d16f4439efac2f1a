# Tenth pilot for three_blocks (issue 28): selection seeds 901-904,
# selection scenes (seed_base 3000000000, 50 scenes). Declared before its
# first run.
# What the eighth and ninth pilots showed: with Put's 15 x 15 grid head the
# third put is learned on some seeds and never on others (0.78, 0.30, 0.88,
# 0.12); its positive samples are few (11-24 theta-explored ones in 16 000
# steps) and spread over a large free area, so 225 cells of 9.3 mm get one
# or two samples each and the argmax generalises poorly.
# Question: does a coarse grid (grid_cells 5: 2.8 cm cells, about a block's
# size less its drift; 25 cells, so several positives per cell) learn the
# third put on every seed?
# Control: contents-uniform-outcomes-grid (15 cells) in grid/, same seeds and
# scenes; contents-uniform-outcomes without a grid in outcomes/.
#
#   build/bin/skillseq compare --config docs/results/benchmark_pilot/grid_coarse.yaml -j 2 --out docs/results/benchmark_pilot/grid_coarse
learner: ../../../data/experiments/learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [901, 902, 903, 904]
eval: {episodes: 50, seed_base: 3000000000}
jobs: 2
methods:
  - name: contents-uniform-outcomes-grid5
    method: improved
    learner: {high_level: {state: skills_outcomes}, low_level: {parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents, grid_skills: [put], grid_cells: 5}}
