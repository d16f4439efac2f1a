#!/usr/bin/env python3
"""The README's family table, from family.csv: one row per task (its expert's
skill count, run length, and each variant's final-stage success, mean over
seeds with its 95 % t-interval), then the family mean per variant.
committed_results_check finds each printed row verbatim in README.md once the
README carries the table.

Usage: readme_table.py [RESULTS_DIR] [--write README.md]
(--write: replace the README's table, from its `| task (skills, steps) |` line
through its `| **family mean** |` line, with the rows printed.)
"""
import csv
import os
import sys


def table(root):
    lines = []
    rows = list(csv.DictReader(open(os.path.join(root, "family.csv"), newline="")))
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    tasks = sorted(dict.fromkeys((int(r["plan_length"]), r["task"], r["steps"]) for r in rows))
    cell = {(r["task"], r["variant"]): r for r in rows}
    lines.append("| task (skills, steps) | " + " | ".join(variants) + " |")
    lines.append("|---|" + "---|" * len(variants))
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
        lines.append(f"| {task} ({length}, {steps}) | " + " | ".join(out) + " |")
    lines.append("| **family mean** | " + " | ".join(
        f"**{sum(m) / len(m):.2f}** ({sum(x >= 0.8 for x in m)}/{len(m)} >= 0.80)" if m else "-" for m in means.values())
        + " |")
    return lines


def main():
    args = sys.argv[1:]
    readme = None
    if "--write" in args:
        at = args.index("--write")
        readme = args[at + 1]
        del args[at:at + 2]
    root = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    rows = table(root)
    if readme is None:
        sys.stdout.write("".join(r + "\n" for r in rows))
        return
    text = open(readme).read().split("\n")
    begin = next(i for i, l in enumerate(text) if l.startswith("| task (skills, steps) |"))
    end = next(i for i in range(begin, len(text)) if text[i].startswith("| **family mean** |"))
    open(readme, "w").write("\n".join(text[:begin] + rows + text[end + 1:]))


if __name__ == "__main__":
    main()
