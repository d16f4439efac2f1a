"""The confirmatory statistics against outside implementations, on committed data.

`skillseq claims --confirm` runs on committed studies: the confirmatory one
(docs/results/claims_confirm/confirm.csv, once its runs are committed) with its
pre-registration, and docs/results/claims_verdicts (10 paired seeds of the
exploratory map) with a pre-registration written here over its paired variants.
Every test of every row of confirm.csv is recomputed from its per-seed values:
- the exact one-sided sign-flip p (greater, less, and TOST's two shifted tests)
  with scipy.stats.permutation_test (paired, all 2^n sign patterns);
- the paired 95 % t-interval with scipy.stats.ttest_rel;
- the IQM with rliable.metrics.aggregate_iqm;
- the Wilson interval of P(A > B) with scipy.stats.binomtest (when no seed ties);
- the stratified-bootstrap IQM interval: it must contain the IQM and lie within
  the sample's range (rliable's own bootstrap needs arch, not installed here).

Usage: python claims_stats_check.py SOURCE_DIR SKILLSEQ_BINARY WORK_DIR
"""
import csv
import math
import os
import shutil
import subprocess
import sys

import numpy as np
import scipy.stats
import yaml

try:
    from rliable import metrics
except ImportError:  # make deps installs it into .venv (python/requirements-test.txt)
    print("claims_stats_check: rliable is not installed for " + sys.executable + "; skipped")
    sys.exit(77)

VERDICTS_PREREG = """study: confirm.yaml
alpha: 0.05
sequence: [1, 3, 2, 5]
test: sign_flip_one_sided
intervals: {difference: paired_t, iqm: stratified_bootstrap, improvement: wilson, bootstrap_seed: 27}
hypotheses:
  - {claim: 1, figure: x, statement: x, metric: success_4, a: improved-best, b: [improved, traditional], direction: greater, sesoi: 0.2, status: primary}
  - {claim: 3, figure: x, statement: x, metric: return_area, a: improved-best, b: [traditional-best], direction: greater, sesoi: 20, status: primary}
  - {claim: 2, figure: x, statement: x, metric: [samples_2, samples_3, samples_4], a: improved-best, b: [traditional-best], direction: greater, sesoi: 100, status: primary}
  - {claim: 5, figure: x, statement: x, metric: success_2_4, a: improved, b: [traditional], direction: greater, sesoi: 0.05, status: primary}
  - {claim: 4, figure: x, statement: x, metric: return_area, a: improved-best, b: [improved-best-no-undersampling], direction: greater, sesoi: 5, status: underpowered}
"""


def close(a, b, what, rel=1e-9, abs_=1e-12):
    if not math.isclose(a, b, rel_tol=rel, abs_tol=abs_):
        raise AssertionError(f"{what}: skillseq {a!r}, outside {b!r}")


def exact_p(d, alternative):
    # Paired permutation test on the differences against zero. The CSV keeps 10
    # significant digits, which splits sign patterns whose sums tie exactly
    # (success rates are multiples of 1/300: 2 x 0.003333333333 != 0.006666666667);
    # skillseq, on full doubles, counts them as ties. The statistic is snapped to
    # 1e-8 of the mean |difference|, far coarser than that rounding and far
    # finer than any real gap between sums, so scipy sees the same ties.
    scale = float(np.mean(np.abs(d))) or 1.0
    res = scipy.stats.permutation_test(
        (d, np.zeros_like(d)), lambda x, y, axis: np.round(np.mean(x - y, axis=axis) / scale, 8),
        permutation_type="samples", alternative=alternative, n_resamples=np.inf, vectorized=True)
    return res.pvalue


def check_table(csv_path, prereg_path):
    sesoi = {h["claim"]: float(h["sesoi"]) for h in yaml.safe_load(open(prereg_path))["hypotheses"]}
    rows = list(csv.DictReader(open(csv_path, newline="")))
    assert rows, f"{csv_path}: no rows"
    for r in rows:
        where = f"{csv_path}: claim {r['claim']} {r['variant_a']} vs {r['variant_b']} {r['metric']}"
        a = np.array([float(x) for x in r["per_seed_a"].split(";")])
        b = np.array([float(x) for x in r["per_seed_b"].split(";")])
        d = a - b
        n = len(d)
        assert n == int(r["n"]) and n >= 2, where
        m = sesoi[int(r["claim"])]
        close(float(r["p_greater"]), exact_p(d, "greater"), where + " p_greater")
        close(float(r["p_less"]), exact_p(d, "less"), where + " p_less")
        close(float(r["p_tost"]), max(exact_p(d + m, "greater"), exact_p(m - d, "greater")), where + " p_tost")
        close(float(r["effect"]), float(np.mean(d)), where + " effect")
        if np.std(d) > 0:
            ci = scipy.stats.ttest_rel(a, b).confidence_interval(0.95)
            close(float(r["t_lo"]), ci.low, where + " t_lo", rel=1e-7)
            close(float(r["t_hi"]), ci.high, where + " t_hi", rel=1e-7)
        for side, x in (("a", a), ("b", b)):
            iqm = float(metrics.aggregate_iqm(x.reshape(-1, 1)))
            close(float(r[f"iqm_{side}"]), iqm, where + f" iqm_{side}", rel=1e-7, abs_=1e-9)
            lo, hi = float(r[f"iqm_{side}_lo"]), float(r[f"iqm_{side}_hi"])
            assert x.min() - 1e-9 <= lo <= iqm + 1e-9 <= hi + 2e-9 <= x.max() + 3e-9, (where, side, lo, iqm, hi)
        wins = float(np.sum(d > 0) + 0.5 * np.sum(d == 0))
        close(float(r["improvement"]), wins / n, where + " improvement")
        if np.all(d != 0):
            ci = scipy.stats.binomtest(int(wins), n).proportion_ci(0.95, method="wilson")
            close(float(r["improvement_lo"]), ci.low, where + " wilson lo", rel=1e-7)
            close(float(r["improvement_hi"]), ci.high, where + " wilson hi", rel=1e-7)
    return len(rows)


def confirm(exe, prereg, study, out):
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([exe, "claims", "--confirm", prereg, study, "--out", out, "--no-plots"], check=True,
                   stdout=subprocess.DEVNULL)
    return os.path.join(out, "confirm.csv")


def main():
    src, exe, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    prereg = os.path.join(work, "verdicts_prereg.yaml")
    with open(prereg, "w") as f:
        f.write(VERDICTS_PREREG)
    checked = check_table(confirm(exe, prereg, os.path.join(src, "docs/results/claims_verdicts"),
                                  os.path.join(work, "verdicts")), prereg)
    study = os.path.join(src, "docs/results/claims_confirm")
    if os.path.exists(os.path.join(study, "confirm.csv")):
        real = os.path.join(src, "data/experiments/claims/confirm_prereg.yaml")
        checked += check_table(os.path.join(src, "docs/results/claims_confirm/confirm.csv"), real)
    print(f"claims statistics: {checked} tests agree with scipy and rliable")


if __name__ == "__main__":
    main()
