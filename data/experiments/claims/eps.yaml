# Issue 12, claim 'the improved exploration beats the traditional one' (paper §III-E,
# its eps = 0.7 argument): both levels' epsilon (equal at each cell) in {0.15, 0.3, 0.5, 0.7}
# for traditional, improved and improved-literal.
#   skillseq compare --config data/experiments/claims/eps.yaml -j 2 --out results/claims_eps
# 60 runs of 10 000 steps (~10 min each on an idle core with 10-scene evaluations; the
# 20 evaluations on 50 scenes add up to 10 000 greedy skill calls a run). Not run yet. Schema: ../paper.yaml.
learner: ../learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5]
eval: {every: 500, episodes: 50}
jobs: 2
methods:
  - name: traditional-eps0.15
    method: traditional
    learner: {high_level: {epsilon: 0.15}, low_level: {epsilon: 0.15}}
  - name: traditional-eps0.3
    method: traditional
    learner: {high_level: {epsilon: 0.3}, low_level: {epsilon: 0.3}}
  - name: traditional-eps0.5
    method: traditional
    learner: {high_level: {epsilon: 0.5}, low_level: {epsilon: 0.5}}
  - name: traditional-eps0.7
    method: traditional
    learner: {high_level: {epsilon: 0.7}, low_level: {epsilon: 0.7}}
  - name: improved-eps0.15
    method: improved
    learner: {high_level: {epsilon: 0.15}, low_level: {epsilon: 0.15}}
  - name: improved-eps0.3
    method: improved
    learner: {high_level: {epsilon: 0.3}, low_level: {epsilon: 0.3}}
  - name: improved-eps0.5
    method: improved
    learner: {high_level: {epsilon: 0.5}, low_level: {epsilon: 0.5}}
  - name: improved-eps0.7
    method: improved
    learner: {high_level: {epsilon: 0.7}, low_level: {epsilon: 0.7}}
  - name: improved-literal-eps0.15
    method: improved-literal
    learner: {high_level: {epsilon: 0.15}, low_level: {epsilon: 0.15}}
  - name: improved-literal-eps0.3
    method: improved-literal
    learner: {high_level: {epsilon: 0.3}, low_level: {epsilon: 0.3}}
  - name: improved-literal-eps0.5
    method: improved-literal
    learner: {high_level: {epsilon: 0.5}, low_level: {epsilon: 0.5}}
  - name: improved-literal-eps0.7
    method: improved-literal
    learner: {high_level: {epsilon: 0.7}, low_level: {epsilon: 0.7}}
figures:
  samples: [traditional-eps0.15, improved-eps0.15, traditional-eps0.7, improved-eps0.7]
