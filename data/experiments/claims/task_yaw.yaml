# The task with the block's yaw in the learner's observation (env.observe_block_yaw), for
# claims/best_yaw.yaml. Every other key takes its default, which equals data/task.yaml's
# value (tests/defaults_test.cpp checks that), so only the difference is written here.
scene: ../../scenes/drawer.yaml
env:
  observe_block_yaw: true
