#!/usr/bin/env bash
# Sets up (Debian packages), builds Release into build/, then runs the main job: the simulator
# benchmark and a short demo episode written as a .rcg game log (build/demo.rcg).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
"$root/build/bin/benchmark" --sim
"$root/build/bin/demo" --out "$root/build/demo.rcg"
