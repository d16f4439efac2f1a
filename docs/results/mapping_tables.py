#!/usr/bin/env python3
"""results.md's tables of the three mapping studies, from their committed files.

Usage: python3 docs/results/mapping_tables.py [RESULTS_ROOT] [--write RESULTS_MD]
(RESULTS_ROOT defaults to docs/results.)

Reads claims_{exploration_frame,history_state,eps}/summary.csv (written by
`skillseq aggregate`) and the runs' .done markers, and prints the run counts,
the wall-time sums and the markdown tables that docs/results.md quotes, so that
every number there can be regenerated from the committed data. With --write,
each table in RESULTS_MD whose header row starts like one printed here is
replaced by it (the text around the tables is left to the author).
"""
import argparse
import csv
import os
import sys

DEFAULT_ROOT = os.path.dirname(os.path.abspath(__file__))
STUDIES = ["exploration_frame", "history_state", "eps"]
PAPER = {"improved-uniform-world", "traditional-uniform-world"}


def num(x):
    """Summary values as the tables print them: at most 3 decimals, no trailing zeros."""
    v = round(float(x), 3)
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    return s if s != "-0" else "0"


def summary(root, study):
    with open(os.path.join(root, f"claims_{study}", "summary.csv"), newline="") as f:
        return {r["variant"]: r for r in csv.DictReader(f)}


def done_markers(root, study):
    """(runs, summed wall seconds, min, max) over the study's .done markers."""
    runs_dir = os.path.join(root, f"claims_{study}", "runs")
    walls = []
    for variant in sorted(os.listdir(runs_dir)):
        vdir = os.path.join(runs_dir, variant)
        for name in sorted(os.listdir(vdir)):
            if name.endswith(".done"):
                with open(os.path.join(vdir, name)) as f:
                    walls.append(float(f.read().split()[1]))
    return len(walls), sum(walls), min(walls), max(walls)


def stage4(r):
    return f"{num(r['success_4'])} [{num(r['success_4_ci_lo'])}, {num(r['success_4_ci_hi'])}]"


def tables(root):
    """The printed text as lines: the counts, then the tables separated by blank lines."""
    out = []

    def emit(line=""):
        out.append(line)

    for study in STUDIES:
        n, total, lo, hi = done_markers(root, study)
        emit(f"{study}: {n} runs, wall {total:.0f} s ({total / 3600:.2f} h), per run {lo:.0f}-{hi:.0f} s")
    emit()

    def variant_table(study, title, stages, label=lambda v: v):
        """One row per variant: seeds, the given stages' success, stage 4 with its interval."""
        emit(f"| {title} | n | " + "".join(f"stage {k} | " for k in stages) + "stage 4 [95 % CI] |")
        emit("|---|---|" + "---|" * len(stages) + "---|")
        for v, r in summary(root, study).items():
            cells = "".join(f"{num(r[f'success_{k}'])} | " for k in stages)
            emit(f"| {label(v)} | {r['seeds']} | {cells}{stage4(r)} |")
        emit()

    variant_table("exploration_frame", "exploration_frame", (2, 3),
                  lambda v: f"{v} (the paper)" if v in PAPER else v)
    variant_table("history_state", "history_state (improved, paper's low level)", (2,))

    rows = summary(root, "eps")
    eps = ["0.15", "0.3", "0.5", "0.7"]
    for metric, title in (("success_4", "stage 4"), ("success_2", "stage 2")):
        emit(f"| eps (both levels' ε), {title} (n) | " + " | ".join(eps) + " |")
        emit("|---|" + "---|" * len(eps))
        for method in ("traditional", "improved", "improved-literal"):
            cells = []
            for e in eps:
                r = rows[f"{method}-eps{e}"]
                cells.append(f"{num(r[metric])} ({r['seeds']})")
            emit(f"| {method} | " + " | ".join(cells) + " |")
        emit()
    return out


def write(path, lines):
    """Replaces each table of `path` whose header's first cell matches a printed table's."""
    blocks, cur = [], []
    for line in lines + [""]:
        if line.startswith("|"):
            cur.append(line)
        elif cur:
            blocks.append(cur)
            cur = []
    text = open(path).read().split("\n")
    for block in blocks:
        head = block[0].split("|")[1]
        starts = [i for i, l in enumerate(text) if l.startswith("|") and l.split("|")[1] == head]
        if len(starts) != 1:
            sys.exit(f"{path}: {len(starts)} tables start with '|{head}|' (expected 1)")
        i = starts[0]
        j = i
        while j < len(text) and text[j].startswith("|"):
            j += 1
        text[i:j] = block
    open(path, "w").write("\n".join(text))


def main():
    parser = argparse.ArgumentParser(description="results.md's mapping-study tables")
    parser.add_argument("root", nargs="?", default=DEFAULT_ROOT, help="the committed results (default: docs/results)")
    parser.add_argument("--write", metavar="RESULTS_MD", help="replace these tables in this file")
    args = parser.parse_args()
    lines = tables(args.root)
    if args.write:
        write(args.write, lines)
    sys.stdout.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
