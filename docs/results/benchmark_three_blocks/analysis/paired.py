#!/usr/bin/env python3
"""The declared paired tests of the three_blocks follow-ups: final-stage
success of each tested variant against improved-best, paired by seed (same
seeds, same 100 scenes), with the one-sided exact sign-flip p over the paired
differences. Reads each finished run's eval.csv (a run counts once its .done
marker exists); a seed without both runs is listed as pending and the test
waits for all five.

- benchmark_three_blocks (data/experiments/benchmark_three_blocks.yaml, the
  default): contents-uniform against the family benchmark's improved-best.
- benchmark_outcomes (data/experiments/benchmark_outcomes.yaml): H1
  target-outcomes, then H2 contents-uniform-outcomes, against improved-best at
  the same seeds in the same study, in a fixed sequence (H2 is tested only if
  H1 holds).
- benchmark_grid (data/experiments/benchmark_grid.yaml): H1
  contents-uniform-outcomes-grid5 against contents-uniform-outcomes.
- benchmark_control_4001 (data/experiments/benchmark_control_4001.yaml): the
  outcome-marked family study's improved-best-outcomes against improved-best
  at the same seeds on the ten tasks besides three_blocks; H1 (skills_outcomes
  lowers the ten tasks' mean) over the per-seed means.

Usage: paired.py [FOLLOWUP_DIR [BENCHMARK_DIR]] > FOLLOWUP_DIR/analysis/paired.md
       paired.py --study benchmark_outcomes [STUDY_DIR] > STUDY_DIR/analysis/paired.md
       paired.py --study benchmark_grid [STUDY_DIR] > STUDY_DIR/analysis/paired.md
       paired.py --study benchmark_control_4001 [STUDY_DIR [FAMILY_DIR [OUTCOMES_DIR]]] > STUDY_DIR/analysis/paired.md
"""
import csv
import itertools
import math
import os
import sys

# Two-sided 95 % Student t quantiles by degrees of freedom.
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776}
ALPHA = 0.05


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


def successes(study_dir, variant, seeds, task="three_blocks"):
    return {s: final_success(os.path.join(study_dir, task, "runs", variant, f"seed{s}")) for s in seeds}


def fmt(x):
    return "pending" if x is None else f"{x:.2f}"


def print_means(columns):
    for name, values in columns:
        xs = [x for x in values.values() if x is not None]
        if xs:
            m, ci = interval(xs)
            print(f"\n{name}: mean {m:.3f}" + (f", 95 % t-interval [{max(0, ci[0]):.3f}, {min(1, ci[1]):.3f}]" if ci else "")
                  + f" ({len(xs)} seed{'s' if len(xs) > 1 else ''})", end="")
    print("\n")


def sign_flip(pairs):
    """The paired difference's t-interval and the one-sided exact sign-flip p."""
    observed = sum(pairs)
    hits = sum(1 for signs in itertools.product((1, -1), repeat=len(pairs))
               if sum(s * d for s, d in zip(signs, pairs)) >= observed - 1e-12)
    p = hits / 2 ** len(pairs)
    m, ci = interval(pairs)
    return (f"Paired difference {m:+.3f} [{ci[0]:+.3f}, {ci[1]:+.3f}] (95 % t, n = {len(pairs)}); "
            f"one-sided exact sign-flip p = {p:.4f} ({hits} of {2 ** len(pairs)} sign patterns)"), p


def first_followup(follow, bench):
    seeds = [3001, 3002, 3003, 3004, 3005]
    a = successes(follow, "contents-uniform", seeds)
    b = successes(bench, "improved-best", seeds)
    print("# three_blocks: contents-uniform against the benchmark's improved-best\n")
    print("Final-stage success on the benchmark's 100 scenes after 16 000 env steps, per seed; "
          "`docs/results/benchmark_three_blocks/analysis/paired.py` (declared in "
          "data/experiments/benchmark_three_blocks.yaml).\n")
    print("| seed | contents-uniform | improved-best | difference |")
    print("|---|---|---|---|")
    for s in seeds:
        d = None if a[s] is None or b[s] is None else a[s] - b[s]
        print(f"| {s} | {fmt(a[s])} | {fmt(b[s])} | {'pending' if d is None else f'{d:+.2f}'} |")
    print_means((("contents-uniform", a), ("improved-best", b)))
    pairs = [a[s] - b[s] for s in seeds if a[s] is not None and b[s] is not None]
    if len(pairs) < len(seeds):
        print(f"The test waits for all {len(seeds)} pairs: {len(pairs)} finished.")
        return
    text, p = sign_flip(pairs)
    verdict = "holds" if p <= ALPHA else "does not hold"
    print(f"{text}: the declared test at alpha 0.05 **{verdict}**.")


def sequence_followup(study, key, title, seeds, tested, control_name):
    """A follow-up's declared tests of `tested` ((label, variant) in their fixed
    sequence) against `control_name`, all in `study` at `seeds`."""
    control = successes(study, control_name, seeds)
    values = {name: successes(study, name, seeds) for _, name in tested}
    print(f"# three_blocks: {title}\n")
    print("Final-stage success on the benchmark's 100 scenes after 16 000 env steps, per seed (training seeds "
          f"{seeds[0]}-{seeds[-1]}); `docs/results/benchmark_three_blocks/analysis/paired.py --study {key}` "
          f"(declared in data/experiments/{key}.yaml).\n")
    names = [name for _, name in tested] + [control_name]
    print("| seed | " + " | ".join(names) + " |")
    print("|---" * len(names) + "|---|")
    for s in seeds:
        print(f"| {s} | " + " | ".join(fmt(values[n][s] if n in values else control[s]) for n in names) + " |")
    print_means([(name, values[name]) for _, name in tested] + [(control_name, control)])
    print("Tests in the declared fixed sequence at alpha 0.05 (a hypothesis is tested only if every earlier one held):\n")
    still = True
    for label, name in tested:
        pairs = [values[name][s] - control[s] for s in seeds if values[name][s] is not None and control[s] is not None]
        if len(pairs) < len(seeds):
            print(f"- {label}, {name} above {control_name}: waits for all {len(seeds)} pairs ({len(pairs)} finished).")
            still = False
            continue
        text, p = sign_flip(pairs)
        if not still:
            print(f"- {label}, {name} above {control_name}: not tested (an earlier hypothesis did not hold). {text}.")
            continue
        holds = p <= ALPHA
        print(f"- {label}, {name} above {control_name}: {text}: **{'holds' if holds else 'does not hold'}**.")
        still = still and holds


def outcomes_followup(study):
    sequence_followup(study, "benchmark_outcomes", "high_level.state skills_outcomes against improved-best",
                      [4001, 4002, 4003, 4004, 4005],
                      [("H1", "target-outcomes"), ("H2", "contents-uniform-outcomes")], "improved-best")


def grid_followup(study):
    sequence_followup(study, "benchmark_grid", "a 5 x 5 grid head for Put against contents-uniform-outcomes",
                      [4006, 4007, 4008, 4009, 4010], [("H1", "contents-uniform-outcomes-grid5")],
                      "contents-uniform-outcomes")


CONTROL_TASKS = ["block_in_open_drawer", "block_out_of_drawer", "close_drawer", "drawer_block", "drawer_to_drawer",
                 "open_drawer", "sort_by_colour", "stack_blocks", "two_blocks", "two_blocks_blue_first"]


def control_followup(study, family, outcomes):
    seeds = [4001, 4002, 4003, 4004, 4005]
    ctrl = {t: successes(study, "improved-best", seeds, t) for t in CONTROL_TASKS}
    marked = {t: successes(family, "improved-best-outcomes", seeds, t) for t in CONTROL_TASKS}
    print("# The family at seeds 4001-4005: improved-best against improved-best-outcomes\n")
    print("Final-stage success on the benchmark's 100 scenes at the budget rule's last evaluation, mean over the "
          "training seeds 4001-4005; improved-best from docs/results/benchmark_control_4001, improved-best-outcomes "
          "(high_level.state skills_outcomes) from docs/results/benchmark_outcomes_family; "
          "`docs/results/benchmark_three_blocks/analysis/paired.py --study benchmark_control_4001` (declared in "
          "data/experiments/benchmark_control_4001.yaml).\n")
    print("| task | improved-best | improved-best-outcomes | paired difference (outcomes - best), 95 % t |")
    print("|---|---|---|---|")
    for t in CONTROL_TASKS:
        a = [ctrl[t][s] for s in seeds if ctrl[t][s] is not None]
        b = [marked[t][s] for s in seeds if marked[t][s] is not None]
        d = [marked[t][s] - ctrl[t][s] for s in seeds if ctrl[t][s] is not None and marked[t][s] is not None]
        cell = lambda xs: "pending" if not xs else f"{sum(xs) / len(xs):.2f} ({len(xs)})"
        if len(d) >= 2:
            m, ci = interval(d)
            diff = f"{m:+.2f} [{ci[0]:+.2f}, {ci[1]:+.2f}] ({len(d)})"
        else:
            diff = "pending"
        print(f"| {t} | {cell(a)} | {cell(b)} | {diff} |")
    three = successes(outcomes, "improved-best", seeds)
    done = [t for t in CONTROL_TASKS if all(ctrl[t][s] is not None for s in seeds)]
    if len(done) == len(CONTROL_TASKS) and all(three[s] is not None for s in seeds):
        means = [(sum(ctrl[t][s] for t in CONTROL_TASKS) + three[s]) / (len(CONTROL_TASKS) + 1) for s in seeds]
        m, ci = interval(means)
        print(f"\nimproved-best's family mean over all 11 tasks at 4001-4005 (three_blocks from "
              f"docs/results/benchmark_outcomes): {m:.3f} [{ci[0]:.3f}, {ci[1]:.3f}] (95 % t over the seeds' means); "
              f"{sum(1 for t in CONTROL_TASKS if sum(ctrl[t].values()) / len(seeds) >= 0.80) + (sum(three.values()) / len(seeds) >= 0.80)}"
              f" of 11 tasks >= 0.80.")
    print("\nH1 (declared): skills_outcomes lowers the mean over the ten tasks; the one-sided exact sign-flip test "
          "over the per-seed differences improved-best minus improved-best-outcomes, alpha 0.05.\n")
    ready = all(ctrl[t][s] is not None and marked[t][s] is not None for t in CONTROL_TASKS for s in seeds)
    if not ready:
        print(f"The test waits for all {len(CONTROL_TASKS) * len(seeds)} pairs of runs.")
        return
    pairs = [sum(ctrl[t][s] - marked[t][s] for t in CONTROL_TASKS) / len(CONTROL_TASKS) for s in seeds]
    print("Per-seed differences: " + ", ".join(f"{s} {d:+.3f}" for s, d in zip(seeds, pairs)) + ".\n")
    text, p = sign_flip(pairs)
    print(f"{text}: H1 **{'holds' if p <= ALPHA else 'does not hold'}**.")


def main():
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    args = sys.argv[1:]
    if args[:1] == ["--study"]:
        results = os.path.join(here, "..")
        if len(args) >= 2 and args[1] == "benchmark_outcomes":
            outcomes_followup(args[2] if len(args) > 2 else os.path.join(results, "benchmark_outcomes"))
        elif len(args) >= 2 and args[1] == "benchmark_grid":
            grid_followup(args[2] if len(args) > 2 else os.path.join(results, "benchmark_grid"))
        elif len(args) >= 2 and args[1] == "benchmark_control_4001":
            dirs = args[2:] + [os.path.join(results, d) for d in
                               ("benchmark_control_4001", "benchmark_outcomes_family", "benchmark_outcomes")][len(args) - 2:]
            control_followup(*dirs[:3])
        else:
            sys.exit("paired.py: --study expects benchmark_outcomes, benchmark_grid or benchmark_control_4001")
        return
    follow = args[0] if args else here
    bench = args[1] if len(args) > 1 else os.path.join(follow, "..", "benchmark")
    first_followup(follow, bench)


if __name__ == "__main__":
    main()
