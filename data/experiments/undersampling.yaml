# Why the faithful under-sampling starves the grasp regression (closing note of
# issue 5): improved with the paper's rule (classes cut to the smallest), with a
# floor of 64 samples per class, and without under-sampling (Fig. 7's ablation).
#   skillseq compare --config data/experiments/undersampling.yaml -j 2 --out results/undersampling
# Schema of the keys: paper.yaml.
learner: learner.yaml
steps: 10000
seeds: [1, 2]
eval: {every: 500, episodes: 10}
jobs: 2
methods:
  - improved
  - name: improved-floor64
    method: improved
    learner: {low_level: {undersample_floor: 64}}
  - name: improved-no-undersampling
    method: improved
    learner: {low_level: {undersample: false}}
figures:
  undersampling: [improved, improved-floor64, improved-no-undersampling]
