#!/usr/bin/env python3
"""The task family's must-holds, from `skillseq tasks --episodes 100 --json`:
at least 10 shipped tasks with the paper's drawer_block among them, skill
sequences from 1 to at least 8 skills, a pair of tasks with one skill set and
different orders (so the skill history matters), and the expert reaching the
last stage in >= 99 % of 100 scenes of every task."""
import json
import subprocess
import sys

skillseq = sys.argv[1]
out = subprocess.run([skillseq, "tasks", "--episodes", "100", "--json"], check=True, capture_output=True, text=True)
tasks = {t["task"]: t for t in json.loads(out.stdout)["tasks"]}
failures = []
if len(tasks) < 10:
    failures.append(f"{len(tasks)} shipped tasks, want >= 10")
if "drawer_block" not in tasks:
    failures.append("drawer_block is not shipped")
lengths = sorted(t["plan_length"] for t in tasks.values())
if not lengths or lengths[0] != 1 or lengths[-1] < 8:
    failures.append(f"expert plan lengths {lengths}: want 1 .. >= 8")
for name, t in sorted(tasks.items()):
    print(f"{name:24s} plan {t['plan_length']:2d}  expert {t['expert_success']:.3f}  {t['expert_plan']}")
    if t["expert_success"] < 0.99:
        failures.append(f"{name}: the expert reaches the last stage in {t['expert_success']:.3f} of 100 scenes, want >= 0.99")
    if t["plan_length"] > t["max_steps"]:
        failures.append(f"{name}: plan of {t['plan_length']} skills over max_steps {t['max_steps']}")
pairs = [(a, b) for a in tasks for b in tasks
         if a < b and sorted(tasks[a]["skills"]) == sorted(tasks[b]["skills"])
         and tasks[a]["expert_plan"] != tasks[b]["expert_plan"]]
if not pairs:
    failures.append("no two tasks share a skill set with different skill orders")
else:
    print("same skill set, different orders:", ", ".join(f"{a}/{b}" for a, b in pairs))
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
