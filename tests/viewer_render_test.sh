#!/usr/bin/env bash
# End-to-end check of the replay viewer: record an oracle episode, build the page,
# render it in headless Chromium at two times and check the pixels
# (tests/viewer_render_check.py). Skips (exit 77) without Chromium, python3 or
# the viewer bundle.
# Usage: viewer_render_test.sh SKILLSEQ_CLI VIEWER_BUNDLE WORK_DIR
set -euo pipefail

cli=$1
bundle=$2
work=$3
here=$(cd "$(dirname "$0")" && pwd)

skip() { echo "SKIPPED: $*"; exit 77; }
chrome=${SKILLSEQ_CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}
[ -n "$chrome" ] || skip "chromium not found (make deps installs Debian's chromium)"
command -v python3 >/dev/null || skip "python3 not found"
[ -s "$bundle" ] || skip "viewer bundle $bundle not built (make deps runs npm ci in bench/viewer; then rebuild)"

mkdir -p "$work"
rm -f "$work"/*.png
"$cli" record --policy oracle --seed 3 --out "$work/episode.json"
SKILLSEQ_VIEWER_BUNDLE=$bundle "$cli" viewer "$work/episode.json" --out "$work/episode.html"

# The camera is given explicitly so the check does not depend on the viewer's default.
cam="-0.5,-2.1,1.5,0.45,-0.42,-0.28"
t1=0.0
# Late in the Pull (the drawer coming out, the block on the table beside it):
# a fixed time would drift into the Put, with the arm in front of the block,
# whenever the physics changes the skills' durations.
t2=$(python3 -c 'import json, sys; print(round(0.8 * json.load(open(sys.argv[1]))["skills"][0]["t_end"], 2))' "$work/episode.json")
"$here/render_episode.sh" "$work/episode.html" "$work/t1.png" "t=$t1&cam=$cam" 800,600
"$here/render_episode.sh" "$work/episode.html" "$work/t2.png" "t=$t2&cam=$cam" 800,600
python3 "$here/viewer_render_check.py" "$work/episode.json" --cam="$cam" --fov 45 \
  "$work/t1.png" "$t1" "$work/t2.png" "$t2"
