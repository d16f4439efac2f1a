#!/bin/bash
# The files of this study to commit: the family index, each task's configs,
# index and summary, and every finished run's small files (a run is finished
# once its .done marker exists; an unfinished one is left out, so a fresh
# machine starts it again rather than resuming without its checkpoint).
# Usage: git add $(docs/results/benchmark/finished_files.sh)
set -eu
cd "$(dirname "$0")"
here=docs/results/benchmark
for f in README.md finished_files.sh family.txt family.md family.csv figures/family_success.* analysis/*; do
  [ -e "$f" ] && echo "$here/$f"
done
for t in */; do
  t=${t%/}
  [ -f "$t/experiment.txt" ] || continue
  for f in "$t"/experiment.txt "$t"/configs/* "$t"/summary.md "$t"/summary.csv "$t"/walltime.csv "$t"/figures/*; do
    [ -e "$f" ] && echo "$here/$f"
  done
  for d in "$t"/runs/*/*.done; do
    [ -e "$d" ] || continue
    r=${d%.done}
    echo "$here/$d"
    for f in config.yaml episodes.csv eval.csv eval_scenes.csv sources.csv; do
      [ -f "$r/$f" ] && echo "$here/$r/$f"
    done
  done
done
