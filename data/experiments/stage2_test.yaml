# Learner settings of the real-env tests (tests/learning_real_test.cpp): a
# 300-step run of the improved scheme that must reach stage 2. The test narrows
# data/task.yaml's scene randomization and Pull/Grasp bounds in code (stage2Task
# there) and sets 4 skill calls per episode; here the low level explores more
# and learns 10x faster than the paper's 1e-4, and evaluation uses 4 scenes.
method: improved
high_level:
  epsilon: 0.15
  learning_rate: 0.1
  gamma: 0.9
low_level:
  epsilon: 0.3
  adam: {learning_rate: 1.0e-3}
  epochs: 20
eval:
  every: 100
  episodes: 4
  seed_base: 1000000000
checkpoint:
  every: 10
progress:
  every: 10
