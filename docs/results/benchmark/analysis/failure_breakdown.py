#!/usr/bin/env python3
"""Where each method stops on each task of the family benchmark, stage by
stage: for the final greedy evaluation of every finished run (all seeds'
scenes, from each run's eval_scenes.csv, as family.csv's stop_share_per_stage),
the share of scenes whose furthest stage is each one, named by the first goal
stage they miss (the skill instance that did not succeed: blue_grasped is
grasp:blue). Reads family.txt and family.csv; prints Markdown.

Usage: failure_breakdown.py [RESULTS_DIR] > RESULTS_DIR/analysis/failures.md
"""
import csv
import os
import sys


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    stages = {}
    for line in open(os.path.join(root, "family.txt")):
        words = line.split()
        if words and words[0] == "task":
            stages[words[1]] = words[4].split(",")
    rows = list(csv.DictReader(open(os.path.join(root, "family.csv"), newline="")))
    print("# Where each method stops (final evaluation, every finished seed's scenes)\n")
    print("Share of scenes whose first missed stage is the one named (`done`: every stage reached); "
          "from family.csv, `docs/results/benchmark/analysis/failure_breakdown.py`.\n")
    for task, names in stages.items():
        cells = [r for r in rows if r["task"] == task]
        if not cells:
            continue
        print(f"## {task}\n")
        print("| variant | seeds | " + " | ".join(names) + " | done |")
        print("|---|---|" + "---|" * (len(names) + 1))
        for r in cells:
            share = [float(x) for x in r["stop_share_per_stage"].split(";")]
            print(f"| {r['variant']} | {r['seeds']} | " + " | ".join(f"{x:.2f}" for x in share) + " |")
        print()


if __name__ == "__main__":
    main()
