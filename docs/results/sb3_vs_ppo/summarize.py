#!/usr/bin/env python3
"""Summary of the SB3-vs-PPO study (run.sh): each seed's last evaluation (50
scenes at 10 000 steps), the mean and sample std over seeds, and an exact
two-sided permutation test of the difference of means (all C(10, 5) = 252
splits of the 10 runs; unpaired: the seeds share the evaluation scenes, not the
training scenes). Writes OUT/summary.csv and OUT/summary.md (and prints it).
Usage: summarize.py OUT
"""

import csv
import itertools
import os
import statistics
import sys

SEEDS = [1, 2, 3, 4, 5]
METRICS = ["success_1", "success_2", "success_3", "success_4", "mean_return", "mean_steps"]


def eval_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def permutation_p(a, b):
    """Share of the equal-size splits of a + b whose |mean difference| >= the observed one."""
    pooled, k = a + b, len(a)
    observed = abs(statistics.mean(a) - statistics.mean(b))
    hits = total = 0
    for idx in itertools.combinations(range(len(pooled)), k):
        x = [pooled[i] for i in idx]
        y = [pooled[i] for i in range(len(pooled)) if i not in idx]
        total += 1
        hits += abs(statistics.mean(x) - statistics.mean(y)) >= observed - 1e-12
    return hits / total


def main(out):
    runs = {
        "ppo (project, H-PPO)": {s: os.path.join(out, "ppo", "runs", "ppo", f"seed{s}", "eval.csv") for s in SEEDS},
        "sb3 ppo (FlatBoxAction)": {s: os.path.join(out, "sb3", f"seed{s}", "eval.csv") for s in SEEDS},
    }
    final, curves = {}, {}
    for name, paths in runs.items():
        final[name] = {s: eval_rows(p)[-1] for s, p in paths.items()}
        curves[name] = {s: eval_rows(p) for s, p in paths.items()}
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["method", "seed", "env_steps"] + METRICS)
        for name, rows in final.items():
            for s, r in rows.items():
                w.writerow([name, s, r["env_steps"]] + [r[m] for m in METRICS])
    lines = ["# SB3's PPO against the project's PPO on the drawer task", "",
             "10 000 env steps, seeds 1-5, greedy policy on the 50 evaluation scenes 1e9 .. 1e9+49 "
             "(`docs/results/sb3_vs_ppo/run.sh`; per-seed rows in summary.csv).", "",
             "| method | " + " | ".join(METRICS) + " |", "|---" * (len(METRICS) + 1) + "|"]
    names = list(final)
    for name in names:
        cells = []
        for m in METRICS:
            v = [float(final[name][s][m]) for s in SEEDS]
            cells.append(f"{statistics.mean(v):.3f} ± {statistics.stdev(v):.3f}")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines += ["", "Mean ± sample std over the 5 seeds. Exact permutation test, two-sided, of the difference of means:", ""]
    for m in METRICS:
        a = [float(final[names[0]][s][m]) for s in SEEDS]
        b = [float(final[names[1]][s][m]) for s in SEEDS]
        diff = statistics.mean(b) - statistics.mean(a)
        lines.append(f"- {m}: sb3 - ppo = {diff:+.3f}, p = {permutation_p(a, b):.3f}")
    lines += ["", "Per seed (success_1 .. success_4, mean_return):", ""]
    for name in names:
        for s in SEEDS:
            r = final[name][s]
            lines.append(f"- {name} seed {s}: " + " ".join(r[m] for m in METRICS[:4]) + f", return {r['mean_return']}")
    lines += ["", "Mean over seeds by evaluation step (success_1 / success_2 / mean_return):", "",
              "| env_steps | " + " | ".join(names) + " |", "|---|---|---|"]
    steps = [r["env_steps"] for r in curves[names[0]][SEEDS[0]]]
    for i, step in enumerate(steps):
        cells = []
        for name in names:
            rows = [curves[name][s][i] for s in SEEDS if i < len(curves[name][s])]
            cells.append(" / ".join(f"{statistics.mean(float(r[m]) for r in rows):.3f}"
                                    for m in ("success_1", "success_2", "mean_return")))
        lines.append(f"| {step} | " + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(text)
    print(text, end="")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "results/sb3_vs_ppo")
