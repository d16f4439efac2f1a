#!/usr/bin/env python3
"""The follow-up's declared test (data/experiments/benchmark_three_blocks.yaml):
three_blocks' final-stage success of contents-uniform against the family
benchmark's improved-best, paired by seed (same seeds, same 100 scenes), with
the one-sided exact sign-flip p over the paired differences. Reads each
finished run's eval.csv (a run counts once its .done marker exists); a seed
without both runs is listed as pending and the test waits for all five.

Usage: paired.py [FOLLOWUP_DIR [BENCHMARK_DIR]] > FOLLOWUP_DIR/analysis/paired.md
"""
import csv
import itertools
import math
import os
import sys

SEEDS = [3001, 3002, 3003, 3004, 3005]
# Two-sided 95 % Student t quantiles by degrees of freedom.
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776}


def final_success(run):
    """The last evaluation's last-stage success of a finished run, else None."""
    if not os.path.exists(run + ".done"):
        return None
    rows = list(csv.DictReader(open(os.path.join(run, "eval.csv"), newline="")))
    last = max((c for c in rows[-1] if c.startswith("success_")), key=lambda c: int(c.split("_")[1]))
    return float(rows[-1][last])


def interval(xs):
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, None
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))
    h = T95[len(xs) - 1] * sd / math.sqrt(len(xs))
    return m, (m - h, m + h)


def main():
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    follow = sys.argv[1] if len(sys.argv) > 1 else here
    bench = sys.argv[2] if len(sys.argv) > 2 else os.path.join(follow, "..", "benchmark")
    a = {s: final_success(os.path.join(follow, "three_blocks", "runs", "contents-uniform", f"seed{s}")) for s in SEEDS}
    b = {s: final_success(os.path.join(bench, "three_blocks", "runs", "improved-best", f"seed{s}")) for s in SEEDS}
    print("# three_blocks: contents-uniform against the benchmark's improved-best\n")
    print("Final-stage success on the benchmark's 100 scenes after 16 000 env steps, per seed; "
          "`docs/results/benchmark_three_blocks/analysis/paired.py` (declared in "
          "data/experiments/benchmark_three_blocks.yaml).\n")
    print("| seed | contents-uniform | improved-best | difference |")
    print("|---|---|---|---|")
    fmt = lambda x: "pending" if x is None else f"{x:.2f}"
    for s in SEEDS:
        d = None if a[s] is None or b[s] is None else a[s] - b[s]
        print(f"| {s} | {fmt(a[s])} | {fmt(b[s])} | {'pending' if d is None else f'{d:+.2f}'} |")
    for name, xs in (("contents-uniform", [x for x in a.values() if x is not None]),
                     ("improved-best", [x for x in b.values() if x is not None])):
        if xs:
            m, ci = interval(xs)
            print(f"\n{name}: mean {m:.3f}" + (f", 95 % t-interval [{max(0, ci[0]):.3f}, {min(1, ci[1]):.3f}]" if ci else "")
                  + f" ({len(xs)} seed{'s' if len(xs) > 1 else ''})", end="")
    print("\n")
    pairs = [a[s] - b[s] for s in SEEDS if a[s] is not None and b[s] is not None]
    if len(pairs) < len(SEEDS):
        print(f"The test waits for all {len(SEEDS)} pairs: {len(pairs)} finished.")
        return
    observed = sum(pairs)
    hits = sum(1 for signs in itertools.product((1, -1), repeat=len(pairs))
               if sum(s * d for s, d in zip(signs, pairs)) >= observed - 1e-12)
    p = hits / 2 ** len(pairs)
    m, ci = interval(pairs)
    verdict = "holds" if p <= 0.05 else "does not hold"
    print(f"Paired difference {m:+.3f} [{ci[0]:+.3f}, {ci[1]:+.3f}] (95 % t, n = {len(pairs)}); "
          f"one-sided exact sign-flip p = {p:.4f} ({hits} of {2 ** len(pairs)} sign patterns): "
          f"the declared test at alpha 0.05 **{verdict}**.")


if __name__ == "__main__":
    main()
