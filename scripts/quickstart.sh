#!/usr/bin/env bash
# Sets up (Debian packages), builds Release into build/, then runs the main job: the benchmark
# (simulator throughput, the learned kick against the baseline on the nets shipped in
# data/nets/, and the seconds fresh nets take to learn each speed class) and a short demo
# episode written as a .rcg game log (build/demo.rcg).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
"$root/build/bin/benchmark" --sim --skill kick --train kick
"$root/build/bin/demo" --out "$root/build/demo.rcg"
