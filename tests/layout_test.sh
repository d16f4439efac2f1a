#!/bin/bash
# The source layout the docs promise, checked: bench/ by role, a one-line
# opening comment per bench file, and OMPL behind planning/ (only
# planning/ompl_access.h and planning's .cpp files include OMPL headers;
# outside planning/ and tests/ nothing includes them or ompl_access.h).
# Usage: layout_test.sh SOURCE_DIR
set -u
src=${1:?source dir}
cd "$src" || exit 2
fail=0
bad() { echo "layout: $*"; fail=1; }

# bench/: only the four role folders hold C++ (viewer/ holds the web page).
while IFS= read -r f; do
  case "$f" in
    bench/cli/*|bench/experiment/*|bench/report/*|bench/record/*) ;;
    *) bad "$f: C++ outside bench/{cli,experiment,report,record}/" ;;
  esac
done < <(find bench -path bench/viewer/node_modules -prune -o -type f \( -name '*.cpp' -o -name '*.h' \) -print | sort)
n=0
for f in $(find bench/cli bench/experiment bench/report bench/record -type f | sort); do
  n=$((n + 1))
  head -1 "$f" | grep -q '^// .\{10,\}' || bad "$f: does not open with a one-line // comment"
done
[ "$n" -ge 20 ] || bad "only $n files under bench's role folders"

# OMPL behind planning/.
for f in $(find world skills learning bench python -path bench/viewer/node_modules -prune -o -type f \( -name '*.h' -o -name '*.cpp' \) -print | sort); do
  grep -qE '#include[[:space:]]*[<"]ompl/' "$f" && bad "$f includes an OMPL header"
  grep -q '#include "planning/ompl_access.h"' "$f" && bad "$f includes planning/ompl_access.h"
done
for f in $(find planning -name '*.h' | sort); do
  [ "$f" = planning/ompl_access.h ] && continue
  grep -qE '#include[[:space:]]*[<"]ompl/' "$f" && bad "$f (a public planning header) includes an OMPL header"
  grep -q '#include "planning/ompl_access.h"' "$f" && bad "$f (a public planning header) includes planning/ompl_access.h"
done
grep -q '#include <ompl/' planning/ompl_access.h || bad "planning/ompl_access.h no longer includes OMPL (check this test's rules)"

# The README stays a front door (issue 16: at most about 200 lines).
lines=$(wc -l < README.md)
[ "$lines" -le 200 ] || bad "README.md has $lines lines (at most 200: move detail to docs/)"

[ "$fail" -eq 0 ] && echo "layout: $n bench files in their role folders, each with an opening comment; OMPL only inside planning/"
exit "$fail"
