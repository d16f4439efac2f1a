# Fifth pilot for three_blocks (issue 28): selection seeds 901-904,
# selection scenes (seed_base 3000000000, 50 scenes). Declared before its
# first run. The runs so far show why the third put fails: the low level
# learns each put from its own stage's success, and a second block dropped
# 2-3 cm from the first usually slides in, so those puts become its targets
# and leave no room for the third (docs/results/benchmark_pilot/README.md).
# Question: does training each stage on the samples whose episode got two
# stages further (low_level.confirm_stages 2: a put counts once the next put
# went in too; confirm_min 5: until a stage has five of them, all of its
# samples train, as before) make the third put learned on seeds where
# contents-uniform learns it and where it does not?
# contents-uniform at seeds 903-904 is the control (901-902 are in
# contents_exploration/, made by a build whose contents-uniform draws are the
# same: the new keys are off there).
#
#   build/bin/skillseq compare --config docs/results/benchmark_pilot/contents_confirm.yaml -j 1 --out docs/results/benchmark_pilot/contents_confirm
learner: ../../../data/experiments/learner.yaml
tasks: [three_blocks]
budget: {steps_per_plan_skill: 2000, evaluations: 5}
seeds: [901, 902, 903, 904]
eval: {episodes: 50, seed_base: 3000000000}
jobs: 1
methods:
  - name: contents-uniform-confirm2
    method: improved
    learner: {low_level: {confirm_stages: 2, confirm_min: 5, parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
  - name: contents-uniform
    method: improved
    seeds: [903, 904]
    learner: {low_level: {parameter_frame: object, exploration: uniform, input_bounds: randomization, steps_per_update: 40, input: target_contents}}
