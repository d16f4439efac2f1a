#!/bin/bash
# One viewer screenshot per shipped task: the expert's episode of scene 3,
# shown when its last Put or Grasp ends (the blocks where the task wants them,
# drawers still open), or at its end for a task without either. Writes docs/img/tasks/TASK.png.
# Usage: docs/img/tasks/render_tasks.sh [SKILLSEQ] [VIEWER_BUNDLE]   (from the repository root; needs chromium)
set -eu
exe=${1:-build/bin/skillseq}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for task in $("$exe" tasks --episodes 0 --json | /usr/bin/python3 -c 'import json,sys; print(" ".join(t["task"] for t in json.load(sys.stdin)["tasks"]))'); do
  "$exe" record --policy oracle --task "$task" --seed 3 --out "$work/$task.json" > /dev/null
  "$exe" viewer "$work/$task.json" --out "$work/$task.html" > /dev/null
  t=$(/usr/bin/python3 -c '
import json, sys
e = json.load(open(sys.argv[1]))
ends = [s["t_end"] for s in e["skills"] if s["name"].split(":")[0] in ("put", "grasp")]
print(ends[-1] if ends else e["frames"][-1]["t"])' "$work/$task.json")
  bash "$root/tests/render_episode.sh" "$work/$task.html" "$here/$task.png" "t=$t&cam=0.0,-1.3,0.95,0.65,-0.35,-0.1" 640,480
  echo "$task: t = $t s -> $here/$task.png"
done
