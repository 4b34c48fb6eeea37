#!/usr/bin/env bash
# Sets up (Debian packages), builds Release into build/, then runs the main job: the benchmark
# of the 2v1 / 2v2 attack (greedy, script, rules, PPQ and the learned policies on the nets shipped in
# data/nets/, paired held-out episodes, Wilson intervals, McNemar p against greedy and the best
# baseline, robustness rows against other defenders, the paper's
# figures), which also writes a few episodes per policy as .rcg logs to build/rcg/, and a short
# demo episode written as a .rcg game log (build/demo.rcg).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
"$root/build/bin/benchmark" --rcg-dir "$root/build/rcg"
"$root/build/bin/demo" --out "$root/build/demo.rcg"
