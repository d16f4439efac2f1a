#!/bin/bash
# Runs README.md's quick start as written: every line of the first ```sh block
# under "## Quick start" (each must finish in seconds), then its ```python
# block when the Python module is built. A scratch directory stands in for the
# checkout: build/bin/skillseq, data/ and docs/ are links to the real ones.
# Usage: readme_quickstart_test.sh SOURCE_DIR SKILLSEQ_BINARY [PYTHON_PACKAGE_DIR] [WORK_DIR]
set -u
src=${1:?source dir}
exe=${2:?skillseq binary}
pydir=${3:-}
work=${4:-$(mktemp -d)}
rm -rf "$work" && mkdir -p "$work/build/bin" || exit 2
ln -s "$(readlink -f "$exe")" "$work/build/bin/skillseq"
ln -s "$src/data" "$work/data"
ln -s "$src/docs" "$work/docs"

# The section's fenced blocks: LANG then the lines, one file per block.
awk -v dir="$work" '
  /^## / { in_section = ($0 == "## Quick start") }
  in_section && /^```[a-z]+$/ { lang = substr($0, 4); n++; file = dir "/block" n "." lang; next }
  in_section && /^```$/ { file = ""; next }
  file != "" { print > file }
' "$src/README.md"
sh_block=$(ls "$work"/block*.sh 2>/dev/null | head -1)
[ -n "$sh_block" ] || { echo "readme: no \`\`\`sh block under '## Quick start' in README.md"; exit 1; }

cd "$work" || exit 2
ran=0
while IFS= read -r line; do
  case "$line" in ''|'#'*) continue ;; esac
  echo "readme\$ $line"
  start=$(date +%s)
  if ! bash -c "$line" > "$work/out.txt" 2>&1; then
    echo "readme: FAILED: $line"
    tail -20 "$work/out.txt"
    exit 1
  fi
  echo "readme: ok in $(( $(date +%s) - start )) s"
  ran=$((ran + 1))
done < "$sh_block"
[ "$ran" -ge 5 ] || { echo "readme: only $ran commands in the quick start"; exit 1; }

py_block=$(ls "$work"/block*.python 2>/dev/null | head -1)
if [ -n "$py_block" ]; then
  if [ -n "$pydir" ] && [ -d "$pydir/skillseq" ]; then
    PYTHONPATH="$pydir" /usr/bin/python3 "$py_block" || { echo "readme: the Python block failed"; exit 1; }
    echo "readme: the Python block ran"
  else
    echo "readme: the Python block was not run (no built module)"
  fi
fi
echo "readme: $ran quick-start commands ran as written"
