#!/usr/bin/env bash
# A PNG of one frame of a replay page (build/bin/replay or benchmark --rcg-dir), taken with
# Debian's chromium headless: scripts/screenshot.sh PAGE.html FRAME OUT.png [WIDTH HEIGHT]
# (frames count from 0; the page opens that frame paused, in its play-area view).
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: scripts/screenshot.sh PAGE.html FRAME OUT.png [WIDTH HEIGHT]" >&2
  exit 2
fi
page=$1 frame=$2 out=$3 width=${4:-1280} height=${5:-800}
[ -f "$page" ] || { echo "screenshot: $page: no such file" >&2; exit 2; }
case $frame in '' | *[!0-9]*) echo "screenshot: frame '$frame': not a number" >&2; exit 2 ;; esac
browser=${STORMER_CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}
[ -n "$browser" ] || { echo "screenshot: chromium not found (apt-get install chromium)" >&2; exit 2; }
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
tmp="${out%.png}.tmp.$$.png"
"$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --no-first-run \
  --user-data-dir="$profile" --window-size="$width,$height" --screenshot="$tmp" \
  "file://$(realpath "$page")#frame=$frame" >/dev/null 2>&1
mv "$tmp" "$out"
echo "screenshot: frame $frame of $page -> $out"
