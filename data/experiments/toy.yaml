# The learner on the 2-D toy environment (learning/toy_env.h): seconds, not hours.
method: improved
environment:
  kind: toy
  toy: {tolerance: 0.05, travel: 0.2, max_steps: 10}
low_level:
  adam: {learning_rate: 1.0e-3}
  epochs: 20
eval: {every: 1000, episodes: 50, seed_base: 1000000000}
checkpoint: {every: 25}
progress: {every: 200}
