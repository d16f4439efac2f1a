#!/usr/bin/python3
"""Power analysis of the confirmatory claims study (issue 27), from the
committed exploratory data of docs/results/claims_verdicts/ (10 paired seeds of
the paper's method and its counterparts at the best-known low level, 3 of
each baseline).

For each primary hypothesis it takes the committed per-seed paired differences,
and for n = 4 .. 30 seeds estimates the power of the pre-registered test (the
exact one-sided sign-flip test on n paired differences, at the alpha the
gatekeeping order gives it) by simulation: n differences drawn (a) from a
normal with the committed mean and SD ("normal") and (b) by resampling the
committed differences ("resample"). The smaller of the two is the planning
power. Prints power.md (the table data/experiments/claims/confirm.yaml
quotes); deterministic (numpy PCG64 seed 27).

Usage: docs/results/claims_confirm/power.py [ROOT]   (ROOT: the repository, default: here)
"""
import csv
import itertools
import os
import sys

import numpy as np

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")
STUDY = os.path.join(ROOT, "docs", "results", "claims_verdicts", "runs")
ALPHA = 0.05          # one-sided, each hypothesis of the fixed sequence (confirm.yaml)
TARGET = 0.8
SIMS = 4000
MAX_SEEDS = 30
SIGN_FLIP_DRAWS = 4096  # Monte-Carlo sign vectors beyond n = 14 (exact enumeration below)


def last_row(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows[-1], rows


def seeds(variant):
    d = os.path.join(STUDY, variant)
    return sorted(int(s[4:]) for s in os.listdir(d) if s.startswith("seed") and not s.endswith(".done"))


def metric(variant, seed, name):
    run = os.path.join(STUDY, variant, "seed%d" % seed)
    if name.startswith("samples_"):
        row, _ = last_row(os.path.join(run, "episodes.csv"))
        return float(row[name])
    row, rows = last_row(os.path.join(run, "eval.csv"))
    if name == "success_4":
        return float(row["success_4"])
    if name == "success_2_4":
        return (float(row["success_2"]) + float(row["success_3"]) + float(row["success_4"])) / 3
    if name == "return_area":  # as bench/report/claims.cpp: nominal eval steps, trapezoids / span
        every, budget = 2000, 10000
        pts = [(budget if int(r["env_steps"]) >= budget else int(r["env_steps"]) // every * every,
                float(r["mean_return"])) for r in rows]
        area = sum((b[0] - a[0]) * (a[1] + b[1]) / 2 for a, b in zip(pts, pts[1:]))
        return area / (pts[-1][0] - pts[0][0])
    raise ValueError(name)


def differences(a, b, name):
    """Per-seed A - B: paired on shared seeds; with a baseline of fewer seeds,
    every A seed against the baseline's mean (the committed baselines ran 3)."""
    sa, sb = seeds(a), seeds(b)
    va = {s: metric(a, s, name) for s in sa}
    vb = {s: metric(b, s, name) for s in sb}
    if sa == sb:
        return np.array([va[s] - vb[s] for s in sa])
    mb = np.mean(list(vb.values()))
    return np.array([va[s] - mb for s in sa])


_SIGNS = {}


def sign_flip_p(d, rng):
    """Exact one-sided p of the sign-flip test: P(sum of random signs x |d| >= sum d)."""
    n = len(d)
    t = d.sum()
    a = np.abs(d)
    if n <= 14:
        if n not in _SIGNS:
            _SIGNS[n] = np.array(list(itertools.product((1.0, -1.0), repeat=n)))
        signs = _SIGNS[n]
    else:
        signs = rng.choice((1.0, -1.0), size=(SIGN_FLIP_DRAWS, n))
        signs[0] = 1.0  # the observed assignment is one of them
    return float(np.mean(signs @ a >= t - 1e-12))


def power(d, n, rng, mode):
    hits = 0
    for _ in range(SIMS if n <= 10 else SIMS // 4):
        x = rng.normal(d.mean(), d.std(ddof=1), n) if mode == "normal" else rng.choice(d, n)
        hits += sign_flip_p(x, rng) <= ALPHA
    return hits / (SIMS if n <= 10 else SIMS // 4)


# The primaries (confirm.yaml), each a list of (variant A, variant B, metric):
# every one of a hypothesis's tests must pass (intersection-union).
PRIMARIES = [
    ("1", "stage-4 success, improved-best vs each baseline",
     [("improved-best", b, "success_4") for b in ("ppo", "schema", "random")]),
    ("3", "mean greedy return over the run, improved-best vs each baseline",
     [("improved-best", b, "return_area") for b in ("ppo", "schema", "random")]),
    ("2", "positive samples of stages 2, 3, 4, improved-best vs traditional-best",
     [("improved-best", "traditional-best", "samples_%d" % k) for k in (2, 3, 4)]),
    ("4", "mean greedy return over the run, improved-best vs improved-best-no-undersampling",
     [("improved-best", "improved-best-no-undersampling", "return_area")]),
]


def tost_power(d, n, delta, rng, mode):
    """Equivalence within +-delta: both one-sided sign-flip tests (d + delta > 0, d - delta < 0) reject."""
    reps = SIMS if n <= 10 else SIMS // 4
    hits = 0
    sd = d.std(ddof=1)
    for _ in range(reps):
        x = rng.normal(d.mean(), sd, n) if mode == "normal" and sd > 0 else rng.choice(d, n)
        hits += sign_flip_p(x + delta, rng) <= ALPHA and sign_flip_p(delta - x, rng) <= ALPHA
    return hits / reps


def main():
    rng = np.random.Generator(np.random.PCG64(27))
    out = ["# Power of the confirmatory claims study (generated by power.py; do not edit)", "",
           "Committed exploratory data: `docs/results/claims_verdicts/` (07f9a83's physics). Test: exact one-sided "
           "sign-flip on paired seeds at alpha %.2f (each hypothesis of the fixed sequence); power: share of %d "
           "simulated studies of n seeds that reject every test of the hypothesis (smaller of a normal model "
           "with the committed mean and SD, and resampling the committed differences)." % (ALPHA, SIMS), ""]
    chosen = {}
    for claim, what, tests in PRIMARIES:
        diffs = [differences(a, b, m) for a, b, m in tests]
        out.append("## Claim %s: %s" % (claim, what))
        out.append("")
        for (a, b, m), d in zip(tests, diffs):
            sd = d.std(ddof=1)
            out.append("- %s - %s, %s: n %d, mean %.4g, sd %.4g, dz %s, %d of %d differences > 0" % (
                a, b, m, len(d), d.mean(), sd, "%.2f" % (d.mean() / sd) if sd > 0 else "inf",
                int((d > 0).sum()), len(d)))
        out.append("")
        out.append("| n | power (normal) | power (resample) |")
        out.append("|---|---|---|")
        first = None
        for n in range(4, MAX_SEEDS + 1):
            pw = []
            for mode in ("normal", "resample"):
                joint = 0
                # Intersection-union: all tests must pass; simulate them jointly by seed.
                reps = SIMS if n <= 10 else SIMS // 4
                for _ in range(reps):
                    idx = rng.integers(0, len(diffs[0]), n)
                    ok = True
                    for d in diffs:
                        sd = d.std(ddof=1)
                        x = rng.normal(d.mean(), sd, n) if mode == "normal" and sd > 0 else d[idx]
                        if sign_flip_p(x, rng) > ALPHA:
                            ok = False
                            break
                    joint += ok
                pw.append(joint / reps)
            p = min(pw)
            if first is None and p >= TARGET:
                first = n
            if n <= 20 or n % 5 == 0:
                out.append("| %d | %.3f | %.3f |" % (n, pw[0], pw[1]))
            if first is not None and n >= first + 2 and n > 12:
                break
        chosen[claim] = first
        out.append("")
        out.append("Smallest n with power >= %.1f: %s" % (TARGET, first if first else "more than %d" % MAX_SEEDS))
        out.append("")
    # Claim 5: task schema against PPO, mean success of stages 2-4. The committed
    # baselines ran 3 unpaired seeds each; every schema seed against every PPO
    # seed gives the differences a paired study would see if seeds were exchangeable.
    sch = [metric("schema", s, "success_2_4") for s in seeds("schema")]
    ppo = [metric("ppo", s, "success_2_4") for s in seeds("ppo")]
    d = np.array([a - b for a in sch for b in ppo])
    delta = 0.05
    out.append("## Claim 5: mean success of stages 2-4, schema vs ppo")
    out.append("")
    out.append("- schema seeds %s, ppo seeds %s; all %d schema - ppo differences: mean %.4g, sd %.4g" % (
        " ".join("%.3g" % v for v in sch), " ".join("%.3g" % v for v in ppo), len(d), d.mean(), d.std(ddof=1)))
    out.append("- superiority has no power to plan with (the committed effect is %.3g); the pre-registered "
               "decision for *does not hold* is equivalence within +-%.2f (TOST: two one-sided sign-flip tests "
               "at %.2f)." % (d.mean(), delta, ALPHA))
    out.append("")
    out.append("| n | TOST power (normal) | TOST power (resample) |")
    out.append("|---|---|---|")
    first = None
    for n in range(4, 13):
        pw = [tost_power(d, n, delta, rng, mode) for mode in ("normal", "resample")]
        if first is None and min(pw) >= TARGET:
            first = n
        out.append("| %d | %.3f | %.3f |" % (n, pw[0], pw[1]))
    out.append("")
    out.append("Smallest n with power >= %.1f: %s" % (TARGET, first))
    out.append("")
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
