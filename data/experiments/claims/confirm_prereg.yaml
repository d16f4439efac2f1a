# Pre-registration of the confirmatory claims study (issue 27), committed
# before any of its runs. `skillseq claims --confirm` reads this file and the
# study's runs and decides each claim exactly as written here; everything else
# the study's data shows is exploratory. tests/claims_confirm_check.py checks
# that every run records a revision descending from the commit that added this
# file, and that this file and confirm.yaml are unchanged since that commit.
#
# Design (confirm.yaml): 6 variants x 16 fresh training seeds (1001-1016), each
# run 10 000 environment steps, greedy evaluations on 100 fresh scenes
# (seed_base 2000000000) every 2 000 steps; every variant at every seed, so each
# comparison is paired by training seed and by scene. The unit is the training
# seed: a hypothesis's statistic is computed from the 16 per-seed differences
# A - B of its metric.
#
# Seeds: claim 2 decides the number. power.md (docs/results/claims_confirm/power.py
# on the committed exploratory data of docs/results/claims_verdicts/, the same
# variants at 10 paired seeds) gives its intersection-union test power 0.833 /
# 0.885 at 15 seeds and 0.885 / 0.924 at 16 (normal model / resampling the
# committed differences; target 0.8); claims 1 and 3 reach power 1 at 5 seeds,
# claim 5's equivalence test at 5 (power.md). Claim 4 would need more than 30
# seeds (power 0.51 / 0.53 at 16): it is declared underpowered below and gets no
# verdict.
study: confirm.yaml
alpha: 0.05
# Superiority hypotheses are tested one-sided in this fixed order, each at the
# full alpha, as long as every earlier one held; the first that does not hold
# stops the sequence (later ones cannot hold). The near-certain claims go first
# and spend nothing; claim 2, the one the seeds were chosen for, gets the full
# alpha.
sequence: [1, 3, 2, 5]
# Every primary that does not hold is then tested for "does not hold": a
# significant reversal (the one-sided sign-flip test in the other direction) or
# equivalence within its smallest effect of interest (TOST: both one-sided
# sign-flip tests of d + sesoi > 0 and d - sesoi < 0; its p is the larger). Per
# test the smaller of those two p-values; per claim the smallest over its tests
# times their number (Bonferroni within the claim, capped at 1); these claim
# p-values form one Holm family at alpha. A claim that neither holds nor does
# not hold is inconclusive.
test: sign_flip_one_sided   # exact: all 2^16 sign vectors of the 16 paired differences
intervals:
  difference: paired_t      # 95 % two-sided t-interval of the mean per-seed difference
  iqm: stratified_bootstrap # IQM per variant, 95 % percentile interval, 10 000 resamples of seeds
  improvement: wilson       # P(A > B): share of seeds with A > B (ties count half), Wilson 95 % on that count
  bootstrap_seed: 27
hypotheses:
  - claim: 1
    figure: Fig. 5, stage 4
    statement: the method completes stage 4 and the baselines do not
    metric: success_4          # final greedy stage-4 success on the 100 scenes (eval.csv, last row)
    a: improved-best
    b: [ppo, schema, random]   # intersection-union: A must beat each baseline
    direction: greater
    sesoi: 0.2
    status: primary
  - claim: 3
    figure: Fig. 4
    statement: the method learns faster than the baselines (reward)
    metric: return_area        # mean greedy return over the run (trapezoids over the nominal evaluation steps / span)
    a: improved-best
    b: [ppo, schema, random]
    direction: greater
    sesoi: 20
    status: primary
  - claim: 2
    figure: Fig. 6
    statement: improved exploration collects more positive samples than traditional in stages 2, 3 and 4
    metric: [samples_2, samples_3, samples_4]  # final cumulative positive samples (episodes.csv, last row); intersection-union
    a: improved-best
    b: [traditional-best]
    direction: greater
    sesoi: 100
    status: primary
  - claim: 5
    figure: Fig. 5, stages 2-4
    statement: task schema beats PPO in stages 2-4
    metric: success_2_4        # final greedy success averaged over stages 2, 3, 4
    a: schema
    b: [ppo]
    direction: greater
    sesoi: 0.05
    status: primary
  - claim: 4
    figure: Fig. 7
    statement: under-sampling raises the reward
    metric: return_area
    a: improved-best
    b: [improved-best-no-undersampling]
    direction: greater
    sesoi: 5
    status: underpowered       # power 0.51 / 0.53 at 16 seeds (power.md): effect and interval reported, no verdict
