#!/usr/bin/env bash
# Renders a `skillseq viewer` page to a PNG with headless Chromium.
# Usage: tests/render_episode.sh PAGE.html OUT.png [URL_PARAMS] [WIDTH,HEIGHT]
#   URL_PARAMS: the page's query, e.g. "t=2.5" or "t=2.5&cam=-0.5,-2.1,1.5,0.45,-0.42,-0.28"
# Chromium: $SKILLSEQ_CHROMIUM, else chromium / chromium-browser on PATH.
# Exits 77 (ctest's skip code) when no Chromium is installed.
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 PAGE.html OUT.png [URL_PARAMS] [WIDTH,HEIGHT]" >&2
  exit 2
fi
page=$(realpath "$1")
out=$(realpath -m "$2")
query=${3:-}
size=${4:-800,600}

chrome=${SKILLSEQ_CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}
if [ -z "$chrome" ]; then
  echo "SKIPPED: chromium not found (install Debian's chromium: make deps)" >&2
  exit 77
fi

profile=$(mktemp -d)
log=$(mktemp)
trap 'rm -rf "$profile" "$log"' EXIT
rm -f "$out"
# As root Chromium needs --no-sandbox; the closed network needs the
# background-networking flags. WebGL runs on SwiftShader (software) under
# --disable-gpu; --enable-unsafe-swiftshader opts in explicitly, as Chromium
# deprecates the silent fallback. The virtual time budget lets the page load
# and render before the screenshot.
"$chrome" --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --hide-scrollbars --user-data-dir="$profile" --window-size="$size" \
  --virtual-time-budget=5000 --screenshot="$out" \
  "file://$page${query:+?$query}" >"$log" 2>&1 || true
if [ ! -s "$out" ]; then
  echo "render_episode: chromium wrote no screenshot; its output:" >&2
  cat "$log" >&2
  exit 1
fi
echo "rendered $out"
