# Issue 12: is the low level's difficulty the uniform draw over a world box? Exploration
# {uniform, gaussian (noise 0.2 of the half box)} x parameter frame {world, object}, for
# improved and traditional; the two -shifted variants move the relative boxes off the
# oracle's aim points (task_shifted.yaml), separating the frame from the boxes' prior.
#   skillseq compare --config data/experiments/claims/exploration_frame.yaml -j 2 --out results/claims_xf
# 60 runs of 10 000 steps (90-770 s each at 735144c, the object frame's the longest). The
# uniform object-frame pair has 10 seeds: it decides claim 2 where improved collects more
# positives, and 5 paired seeds cannot reach p < 0.05 (sign-flip's smallest p is 2/2^n).
# Results: docs/results/claims_exploration_frame/. Schema: ../paper.yaml.
learner: ../learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5]
eval: {every: 500, episodes: 50}
jobs: 2
methods:
  - name: improved-uniform-world
    method: improved
    learner: {low_level: {exploration: uniform, parameter_frame: world}}
  - name: improved-uniform-object
    method: improved
    seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    learner: {low_level: {exploration: uniform, parameter_frame: object}}
  - name: improved-gaussian-world
    method: improved
    learner: {low_level: {exploration: gaussian, parameter_frame: world}}
  - name: improved-gaussian-object
    method: improved
    learner: {low_level: {exploration: gaussian, parameter_frame: object}}
  - name: improved-uniform-object-shifted
    method: improved
    learner: {environment: {task: task_shifted.yaml}, low_level: {exploration: uniform, parameter_frame: object}}
  - name: improved-gaussian-object-shifted
    method: improved
    learner: {environment: {task: task_shifted.yaml}, low_level: {exploration: gaussian, parameter_frame: object}}
  - name: traditional-uniform-world
    method: traditional
    learner: {low_level: {exploration: uniform, parameter_frame: world}}
  - name: traditional-uniform-object
    method: traditional
    seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    learner: {low_level: {exploration: uniform, parameter_frame: object}}
  - name: traditional-gaussian-world
    method: traditional
    learner: {low_level: {exploration: gaussian, parameter_frame: world}}
  - name: traditional-gaussian-object
    method: traditional
    learner: {low_level: {exploration: gaussian, parameter_frame: object}}
figures:
  samples: [improved-uniform-world, improved-gaussian-object, traditional-uniform-world, traditional-gaussian-object]
