#!/usr/bin/env python3
"""The README's family table, from family.csv: one row per task (its expert's
skill count, run length, and each variant's final-stage success, mean over
seeds with its 95 % t-interval), then the family mean per variant.
committed_results_check finds each printed row verbatim in README.md once the
README carries the table.

Usage: readme_table.py [RESULTS_DIR]
"""
import csv
import os
import sys


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    rows = list(csv.DictReader(open(os.path.join(root, "family.csv"), newline="")))
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    tasks = sorted(dict.fromkeys((int(r["plan_length"]), r["task"], r["steps"]) for r in rows))
    cell = {(r["task"], r["variant"]): r for r in rows}
    print("| task (skills, steps) | " + " | ".join(variants) + " |")
    print("|---|" + "---|" * len(variants))
    means = {v: [] for v in variants}
    for length, task, steps in tasks:
        out = []
        for v in variants:
            r = cell.get((task, v))
            if r is None:
                out.append("-")
                continue
            mean = float(r["final_success"])
            means[v].append(mean)
            if int(r["seeds"]) < 2:
                out.append(f"{mean:.2f} (1 seed)")
            else:
                out.append(f"{mean:.2f} [{float(r['final_success_t_lo']):.2f}, {float(r['final_success_t_hi']):.2f}]")
        print(f"| {task} ({length}, {steps}) | " + " | ".join(out) + " |")
    print("| **family mean** | " + " | ".join(
        f"**{sum(m) / len(m):.2f}** ({sum(x >= 0.8 for x in m)}/{len(m)} >= 0.80)" if m else "-" for m in means.values())
        + " |")


if __name__ == "__main__":
    main()
