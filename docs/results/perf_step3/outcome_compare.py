#!/usr/bin/python3
"""Issue 25's outcome check: final stage-4 success per variant, seeds 1-5, on
the final physics (docs/results/perf_step3/outcome_check/, run by
`skillseq compare --config docs/results/perf_step3/outcome_check.yaml -j 2`)
against the committed runs on 5d49059's physics (claims_best_lowexp for the
best_lowexp variants, claims_verdicts for improved and traditional).

Per variant: the mean over the 5 seeds with its 95 % t-interval, for both; the
new mean must lie inside the committed interval, and the paired difference's
t-interval (same seeds, same 50 scenes) is shown too.
Usage: outcome_compare.py [NEW_DIR]   (default: outcome_check/ beside this file)"""
import csv
import os
import sys

from scipy import stats

here = os.path.dirname(os.path.abspath(__file__))
results = os.path.dirname(here)
new_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "outcome_check")
committed = {
    "improved-best": "claims_best_lowexp",
    "improved-best-lowexp0.5": "claims_best_lowexp",
    "improved-best-lowexp0.5-noise0.3": "claims_best_lowexp",
    "improved": "claims_verdicts",
    "traditional": "claims_verdicts",
}


def final_stage4(run_dir):
    rows = list(csv.DictReader(open(os.path.join(run_dir, "eval.csv"), newline="")))
    return float(rows[-1]["success_4"])


def mean_ci(x):
    m = sum(x) / len(x)
    if len(set(x)) == 1:
        return m, m, m
    lo, hi = stats.t.interval(0.95, len(x) - 1, loc=m, scale=stats.sem(x))
    return m, lo, hi


inside_all = True
print("| variant | committed (5d49059) mean [95 % t] | final physics mean [95 % t] | paired difference [95 % t] | inside |")
print("|---|---|---|---|---|")
for variant, study in committed.items():
    old = [final_stage4(os.path.join(results, study, "runs", variant, f"seed{s}")) for s in range(1, 6)]
    new = [final_stage4(os.path.join(new_dir, "runs", variant, f"seed{s}")) for s in range(1, 6)]
    om, olo, ohi = mean_ci(old)
    nm, nlo, nhi = mean_ci(new)
    dm, dlo, dhi = mean_ci([b - a for a, b in zip(old, new)])
    inside = olo - 1e-12 <= nm <= ohi + 1e-12
    inside_all &= inside
    print(f"| {variant} | {om:.3f} [{olo:.3f}, {ohi:.3f}] | {nm:.3f} [{nlo:.3f}, {nhi:.3f}] | "
          f"{dm:+.3f} [{dlo:+.3f}, {dhi:+.3f}] | {'yes' if inside else 'NO'} |")
print("every new mean inside the committed interval" if inside_all else "some new mean OUTSIDE the committed interval")
