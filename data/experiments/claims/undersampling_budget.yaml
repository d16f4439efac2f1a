# Issue 12, claim 'under-sampling is essential' (Fig. 7) at equal compute: with the epoch rule
# (20 passes) the run without under-sampling also takes many more Adam steps per update; with
# steps_per_update 40 (about 20 passes over a 64-sample set at batch 32) all three data rules
# (the paper's cut to the smallest class, a floor of 64, no under-sampling) take the same steps.
#   skillseq compare --config data/experiments/claims/undersampling_budget.yaml -j 2 --out results/claims_us
# 25 runs of 10 000 steps (~10 min each on an idle core with 10-scene evaluations; the
# 20 evaluations on 50 scenes add up to 10 000 greedy skill calls a run). Not run yet. Schema: ../paper.yaml.
learner: ../learner.yaml
steps: 10000
seeds: [1, 2, 3, 4, 5]
eval: {every: 500, episodes: 50}
jobs: 2
methods:
  - name: improved-epochs
    method: improved
    learner: {low_level: {undersample: true}}
  - name: improved-no-undersampling-epochs
    method: improved
    learner: {low_level: {undersample: false}}
  - name: improved-k40
    method: improved
    learner: {low_level: {undersample: true, steps_per_update: 40}}
  - name: improved-no-undersampling-k40
    method: improved
    learner: {low_level: {undersample: false, steps_per_update: 40}}
  - name: improved-floor64-k40
    method: improved
    learner: {low_level: {undersample: true, undersample_floor: 64, steps_per_update: 40}}
figures:
  undersampling: [improved-k40, improved-floor64-k40, improved-no-undersampling-k40]
  samples: [improved-epochs, improved-k40]
