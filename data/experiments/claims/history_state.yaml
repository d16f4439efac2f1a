# Issue 12, claim 'the skill sequence is the right state for the high level': history n in
# {1, 2, 0 = the whole episode} x state {skills (the paper), skills_outcomes}, improved.
#   skillseq compare --config data/experiments/claims/history_state.yaml -j 2 --out results/claims_hs
# 30 runs of 10 000 steps (~10 min each on an idle core with 10-scene evaluations; the
# 20 evaluations on 50 scenes add up to 10 000 greedy skill calls a run). Not run yet. Schema: ../paper.yaml.
learner: ../learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5]
eval: {every: 500, episodes: 50}
jobs: 2
methods:
  - name: improved-h1-skills
    method: improved
    learner: {high_level: {history: 1, state: skills}}
  - name: improved-h1-skills-outcomes
    method: improved
    learner: {high_level: {history: 1, state: skills_outcomes}}
  - name: improved-h2-skills
    method: improved
    learner: {high_level: {history: 2, state: skills}}
  - name: improved-h2-skills-outcomes
    method: improved
    learner: {high_level: {history: 2, state: skills_outcomes}}
  - name: improved-h0-skills
    method: improved
    learner: {high_level: {history: 0, state: skills}}
  - name: improved-h0-skills-outcomes
    method: improved
    learner: {high_level: {history: 0, state: skills_outcomes}}
figures:
  samples: [improved-h0-skills, improved-h0-skills-outcomes, improved-h1-skills]
