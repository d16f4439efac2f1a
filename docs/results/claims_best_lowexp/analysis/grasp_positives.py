#!/usr/bin/env python3
"""The Grasp's positive samples of trained runs, split by where theta came from.

For each run directory (one with checkpoint.txt: a run under results/, whose
checkpoints are not committed) prints how many of the Grasp's positive samples
came from an exploratory draw and how many from the network, with the mean and
spread of theta's offset from the block (observation entries 0 and 1) in cm.
    python3 grasp_positives.py results/claims_best_lowexp/runs/VARIANT/seed1 ...
"""
import statistics
import sys

GRASP = 1  # SkillId order: pull, grasp, push, put


def grasp_positives(checkpoint):
    """(theta_explored, dx, dy) per Grasp sample; line format of learning/checkpoint.cpp."""
    rows = []
    with open(checkpoint) as f:
        for line in f:
            if not line.startswith("s "):
                continue
            field = line.split()
            skill = int(field[2])
            x, y = float.fromhex(field[4]), float.fromhex(field[5])
            n = int(field[6])
            obs = [float.fromhex(v) for v in field[7:7 + n]]
            if skill == GRASP:
                rows.append((int(field[7 + n]), (x - obs[0]) * 100, (y - obs[1]) * 100))
    return rows


def describe(values):
    return "%+.2f ± %.2f" % (statistics.mean(values), statistics.stdev(values)) if len(values) > 1 else "n/a"


# Over all runs given: the pooled share of each source, and the mean over runs of the
# distance of that source's mean offset from the block centre.
pooled = {0: 0, 1: 0}
distance = {0: [], 1: []}
for run in sys.argv[1:]:
    rows = grasp_positives(run.rstrip("/") + "/checkpoint.txt")
    print(run)
    for explored, name in ((0, "network"), (1, "explored")):
        part = [r for r in rows if r[0] == explored]
        print("  %-8s %5d of %5d (%4.1f %%)  dx %s cm  dy %s cm" % (
            name, len(part), len(rows), 100.0 * len(part) / max(1, len(rows)),
            describe([r[1] for r in part]), describe([r[2] for r in part])))
        pooled[explored] += len(part)
        if part:
            dx = statistics.mean(r[1] for r in part)
            dy = statistics.mean(r[2] for r in part)
            distance[explored].append((dx * dx + dy * dy) ** 0.5)
total = max(1, pooled[0] + pooled[1])
for explored, name in ((0, "network"), (1, "explored")):
    print("all %d runs, %-8s %6d of %6d (%4.1f %%), mean over runs of |mean offset| %.2f cm" % (
        len(sys.argv) - 1, name, pooled[explored], total, 100.0 * pooled[explored] / total,
        statistics.mean(distance[explored]) if distance[explored] else float("nan")))
