# Does the skill history's aliasing explain part of the shortfall (closing note
# of issue 5)? improved with the paper's state (the skill history) and with
# skills_outcomes (each remembered skill also says whether it finished a stage).
#   skillseq compare --config data/experiments/history_state.yaml -j 2 --out results/history_state
# Schema of the keys: paper.yaml.
learner: learner.yaml
steps: 10000
seeds: [1, 2]
eval: {every: 500, episodes: 10}
jobs: 2
methods:
  - improved
  - name: improved-outcomes
    method: improved
    learner: {high_level: {state: skills_outcomes}}
figures:
  samples: [improved, improved-outcomes]
