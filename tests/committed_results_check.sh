#!/bin/bash
# The committed tables regenerate from the committed runs: `skillseq claims --confirm`
# reproduces docs/results/claims_confirm's confirm.csv and confirm.md, whose
# verdicts the README's claims table states; `skillseq claims`
# over the results directories that docs/results/claims_all/claims.csv names
# reproduces claims.csv and claims.md byte for byte, and every table row that
# docs/results/mapping_tables.py prints appears verbatim in docs/results.md, and
# its --write leaves docs/results.md unchanged; the family benchmark's
# committed runs regenerate its family.md, family.csv and analysis/failures.md,
# and the family studies' family.md (benchmark, follow-up, pilots) theirs.
# Usage: committed_results_check.sh SOURCE_DIR SKILLSEQ_BINARY WORK_DIR
set -u
src=${1:?source dir}
exe=${2:?skillseq binary}
work=${3:?work dir}
rm -rf "$work" && mkdir -p "$work" || exit 2
cd "$src" || exit 2
fail=0
bad() { echo "committed results: $*"; fail=1; }

committed=docs/results/claims_all
mapfile -t dirs < <(/usr/bin/python3 - "$committed/claims.csv" <<'EOF'
import csv, sys
seen = []
for row in csv.DictReader(open(sys.argv[1], newline="")):
    if row["results_dir"] not in seen:
        seen.append(row["results_dir"])
print("\n".join(seen))
EOF
)
[ "${#dirs[@]}" -ge 2 ] || bad "$committed/claims.csv names ${#dirs[@]} results directories (expected several)"
if "$exe" claims "${dirs[@]}" --out "$work/claims_all" > "$work/claims.log" 2>&1; then
  for f in claims.csv claims.md; do
    cmp -s "$committed/$f" "$work/claims_all/$f" \
      || { bad "$committed/$f differs from \`skillseq claims ${dirs[*]}\`:"; diff "$committed/$f" "$work/claims_all/$f" | head -20; }
  done
else
  bad "skillseq claims ${dirs[*]} failed:"; tail -5 "$work/claims.log"
fi

# The confirmatory study: its one analysis regenerates byte for byte, and the
# README's claims table quotes its verdicts.
confirm=docs/results/claims_confirm
if "$exe" claims --confirm data/experiments/claims/confirm_prereg.yaml "$confirm" --out "$work/claims_confirm" \
    --no-plots > "$work/confirm.log" 2>&1; then
  for f in confirm.csv confirm.md; do
    cmp -s "$confirm/$f" "$work/claims_confirm/$f" \
      || { bad "$confirm/$f differs from \`skillseq claims --confirm\`:"; diff "$confirm/$f" "$work/claims_confirm/$f" | head -20; }
  done
  while IFS=, read -r claim verdict; do
    grep -q "^| $claim (Fig.*| \*\*$verdict\*\*" README.md || bad "README.md's claims table lacks claim $claim: $verdict"
  done < <(/usr/bin/python3 -c '
import csv, sys
seen = set()
for r in csv.DictReader(open(sys.argv[1], newline="")):
    if r["claim"] not in seen:
        seen.add(r["claim"])
        print(r["claim"] + "," + r["verdict"])' "$confirm/confirm.csv")
else
  bad "skillseq claims --confirm failed:"; tail -5 "$work/confirm.log"
fi

# The family studies (the benchmark, its follow-up, the pilots): each one's
# committed runs (git's copy, not the runs still under way beside them)
# regenerate its family.md and family.csv.
bench=docs/results/benchmark
family=""
for md in $(git ls-files 'docs/results/*family.md'); do
  d=$(dirname "$md")
  git ls-files "$d" | while IFS= read -r f; do mkdir -p "$work/$(dirname "$f")" && cp "$f" "$work/$f"; done
  rm -f "$work/$d/family.md" "$work/$d/family.csv"
  if "$exe" aggregate "$work/$d" --no-plots > "$work/family.log" 2>&1; then
    for f in family.md family.csv; do
      cmp -s "$d/$f" "$work/$d/$f" || { bad "$d/$f differs from \`skillseq aggregate\` of its committed runs:"; diff "$d/$f" "$work/$d/$f" | head -20; }
    done
    family="$family $d"
  else
    bad "skillseq aggregate $d failed:"; tail -5 "$work/family.log"
  fi
done
family="family.md reproduced in${family:- nothing}"
if [ -d "$work/$bench" ]; then
  # analysis/failures.md is what failure_breakdown.py prints from the benchmark's runs.
  if [ -f "$bench/analysis/failures.md" ]; then
    /usr/bin/python3 "$bench/analysis/failure_breakdown.py" "$work/$bench" > "$work/failures.md" 2>&1 &&
      cmp -s "$bench/analysis/failures.md" "$work/failures.md" ||
      { bad "$bench/analysis/failures.md differs from failure_breakdown.py of its committed runs:"; diff "$bench/analysis/failures.md" "$work/failures.md" | head -20; }
    family="$family; $bench/analysis/failures.md reproduced"
  fi
  # Once the README carries the family table, it is the table readme_table.py prints.
  if grep -q '^| task (skills, steps) |' README.md; then
    while IFS= read -r line; do
      grep -qxF -- "$line" README.md || bad "README.md's family table lacks the row: $line"
    done < <(/usr/bin/python3 "$bench/analysis/readme_table.py" "$work/$bench")
    family="$family; README's family table matches"
  fi
  # The follow-up's declared test, from both studies' committed runs.
  follow=docs/results/benchmark_three_blocks
  if [ -f "$follow/analysis/paired.md" ]; then
    /usr/bin/python3 "$follow/analysis/paired.py" "$work/$follow" "$work/$bench" > "$work/paired.md" 2>&1 &&
      cmp -s "$follow/analysis/paired.md" "$work/paired.md" ||
      { bad "$follow/analysis/paired.md differs from paired.py of the committed runs:"; diff "$follow/analysis/paired.md" "$work/paired.md" | head -20; }
    family="$family; $follow/analysis/paired.md reproduced"
  fi
fi
# The second follow-up's declared tests (improved-best is its own control;
# its committed runs are in $work already, copied by the family loop above).
outcomes=docs/results/benchmark_outcomes
if [ -f "$outcomes/analysis/paired.md" ]; then
  /usr/bin/python3 docs/results/benchmark_three_blocks/analysis/paired.py --study benchmark_outcomes "$work/$outcomes" > "$work/paired_outcomes.md" 2>&1 &&
    cmp -s "$outcomes/analysis/paired.md" "$work/paired_outcomes.md" ||
    { bad "$outcomes/analysis/paired.md differs from paired.py --study benchmark_outcomes of the committed runs:"; diff "$outcomes/analysis/paired.md" "$work/paired_outcomes.md" | head -20; }
  family="$family; $outcomes/analysis/paired.md reproduced"
fi
# The third follow-up's declared test (its control is in the same study).
grid=docs/results/benchmark_grid
if [ -f "$grid/analysis/paired.md" ]; then
  /usr/bin/python3 docs/results/benchmark_three_blocks/analysis/paired.py --study benchmark_grid "$work/$grid" > "$work/paired_grid.md" 2>&1 &&
    cmp -s "$grid/analysis/paired.md" "$work/paired_grid.md" ||
    { bad "$grid/analysis/paired.md differs from paired.py --study benchmark_grid of the committed runs:"; diff "$grid/analysis/paired.md" "$work/paired_grid.md" | head -20; }
  family="$family; $grid/analysis/paired.md reproduced"
fi
# The control at seeds 4001-4005 (benchmark_control_4001.yaml): its declared
# test pairs its runs with the outcome-marked family study's, both copied above.
control=docs/results/benchmark_control_4001
if [ -f "$control/analysis/paired.md" ]; then
  /usr/bin/python3 docs/results/benchmark_three_blocks/analysis/paired.py --study benchmark_control_4001 "$work/$control" \
    "$work/docs/results/benchmark_outcomes_family" "$work/$outcomes" > "$work/paired_control.md" 2>&1 &&
    cmp -s "$control/analysis/paired.md" "$work/paired_control.md" ||
    { bad "$control/analysis/paired.md differs from paired.py --study benchmark_control_4001 of the committed runs:"; diff "$control/analysis/paired.md" "$work/paired_control.md" | head -20; }
  family="$family; $control/analysis/paired.md reproduced"
fi

rows=0
while IFS= read -r line; do
  rows=$((rows + 1))
  grep -qxF -- "$line" docs/results.md || bad "docs/results.md lacks the row: $line"
done < <(/usr/bin/python3 docs/results/mapping_tables.py docs/results | grep '^| [a-z]')
[ "$rows" -ge 20 ] || bad "mapping_tables.py printed only $rows table rows"
# --write on a copy must leave it as it is: the tables stand whole and in place.
cp docs/results.md "$work/results.md"
/usr/bin/python3 docs/results/mapping_tables.py docs/results --write "$work/results.md" > /dev/null \
  && cmp -s docs/results.md "$work/results.md" \
  || bad "mapping_tables.py --write changes docs/results.md (regenerate its tables with it)"

[ "$fail" -eq 0 ] && echo "committed results: claims over ${#dirs[@]} directories reproduce $committed; $rows mapping-table rows found in docs/results.md; family: $family"
exit "$fail"
