#!/usr/bin/env bash
# Sets up (Debian packages, and chromium for the replay page's browser test), builds Release into
# build/ and runs the whole test suite.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/deps.sh" --optional chromium fonts-dejavu-core
"$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure -j "$(nproc)"
