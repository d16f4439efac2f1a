# The paper's comparison (Li et al., §IV, Figs. 4-7) plus a planner ablation:
#   skillseq compare --config data/experiments/paper.yaml -j 2 --out results/paper
# or, on a cluster: skillseq sweep --config ... --emit-jobs jobs.txt (docs/experiments.md).
# Keys (checked on load; an unknown key, method or planner stops before any run, with file:line):
#   learner   base learner config, relative to this file (every run starts from it)
#   steps     budget of environment steps (skill executions) per run
#   seeds     run seeds; every method runs every seed unless it has its own seeds:
#   eval      overrides of the learner's eval: section (every, episodes, seed_base)
#   jobs      default for -j
#   methods   a list; each a registered method name, or a mapping
#               {name: VARIANT, method: METHOD, learner: {overrides}, planner: OMPL_NAME, seeds: [..]}
#             name labels the variant (runs/NAME/seedS); learner: is deep-merged into the
#             base learner config; planner: replaces the task file's planner.planner;
#             seeds: the variant's run seeds instead of the study's
#   figures   which variants the comparison figures show:
#               samples (Fig. 6), undersampling (Fig. 7), planner (planner ablation;
#               compare also runs plan-bench on each of these variants' task configs
#               into RESULTS/plan_bench.csv, and the summary puts it beside the runs)
learner: learner.yaml
steps: 10000
seeds: [1, 2]
eval: {every: 500, episodes: 10}
jobs: 2
methods:
  - improved
  - traditional
  - ppo
  - schema
  - random
  - name: improved-no-undersampling
    method: improved
    learner: {low_level: {undersample: false}}
  - name: improved-prm
    method: improved
    planner: PRM
  - name: improved-bitstar
    method: improved
    planner: BITstar
figures:
  samples: [improved, traditional]
  undersampling: [improved, improved-no-undersampling]
  planner: [improved, improved-prm, improved-bitstar]
