# The project's half of the SB3-vs-PPO study (docs/results.md): its PPO baseline
# (H-PPO, learner.yaml's ppo: section) at the study's budget, seeds and scenes.
# run.sh beside this file runs it with stable-baselines3's PPO on the same terms.
learner: ../../../data/experiments/learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5]
eval: {every: 2000, episodes: 50}
jobs: 1
methods:
  - ppo
