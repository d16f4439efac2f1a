#!/usr/bin/python3
"""Tolerance curves of 5d49059 and the final physics side by side, and the
largest difference per skill (issue 25: within 0.05). The curves:
  SKILLSEQ_DATA=DATA BIN tolerance --skill S --episodes 30 --json > tol_NAME_S.json
with 5d49059's binary and data, and the final physics: a binary built from the
tree committed as d548832 (it records a220a2b, dirty) with d548832's data. Usage: tol_compare.py (from any directory)."""
import json
import os

here = os.path.dirname(os.path.abspath(__file__))
worst = 0.0
for s in ["pull", "grasp", "push", "put"]:
    curves = {n: json.load(open(os.path.join(here, f"tol_{n}_{s}.json")))["curve"] for n in ["5d49059", "final"]}
    rates = {n: [round(x["success_rate"], 2) for x in c] for n, c in curves.items()}
    d = max(abs(a - b) for a, b in zip(rates["5d49059"], rates["final"]))
    worst = max(worst, d)
    for n, r in rates.items():
        print(f"{s:6}{n:8}", " ".join(f"{x:.2f}" for x in r))
    print(f"{s:6}max difference {d:.2f}")
print("distances [m]", [round(x["distance"], 3) for x in curves["final"]])
print(f"worst difference {worst:.2f} (issue 25: <= 0.05)")
