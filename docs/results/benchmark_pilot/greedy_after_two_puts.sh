#!/usr/bin/env bash
# For every three_blocks run under the given results directories that still
# holds its checkpoint (checkpoints stay out of git: rerun a run to get it back,
# the same bytes), print its final yellow_in_drawer success (eval.csv's last
# row), the high level's greedy chain and its greedy choice after
# pull > grasp:red > put > grasp:blue > put, with that history's Q row.
#
#   bash docs/results/benchmark_pilot/greedy_after_two_puts.sh build/bin/skillseq \
#     docs/results/benchmark docs/results/benchmark_three_blocks docs/results/benchmark_pilot \
#     > docs/results/benchmark_pilot/greedy_after_two_puts.txt
set -euo pipefail
bin=$1; shift
h5='pull:drawer>grasp:red>put:drawer>grasp:blue>put:drawer'
echo "# run | yellow_in_drawer (last eval) | greedy chain starts with those five | choice after $h5 | Q row (pull:drawer grasp:red grasp:blue grasp:yellow put:drawer push:drawer) | greedy chain"
for root in "$@"; do
  for run in $(find "$root" -path '*three_blocks/runs/*' -name checkpoint.txt -printf '%h\n' | grep -Ev '/runs/(ppo|schema|random)/' | sort); do
    success=$(tail -1 "$run/eval.csv" | cut -d, -f9)
    out=$("$bin" inspect "$run" --episodes 1 --seed-base 3000000000 2>&1)
    chain=$(grep '^greedy chain:' <<<"$out" | sed 's/^greedy chain: //')
    # the history ends a Q row; skills_outcomes marks a skill that finished a
    # stage with '+': there, the history in which all five did
    row=$(grep -E "  pull:drawer\+>grasp:red\+>put:drawer\+>grasp:blue\+>put:drawer\+$" <<<"$out" ||
          grep -E "  $h5$" <<<"$out" || true)
    q=$(awk '{print $1, $2, $3, $4, $5, $6}' <<<"$row")
    best=$(sed -E 's/.*best ([^ ]+) .*/\1/' <<<"$row")
    starts=$([[ $chain == "pull:drawer > grasp:red > put:drawer > grasp:blue > put:drawer >"* ]] && echo yes || echo no)
    echo "$run | $success | $starts | $best | $q | $chain"
  done
done
