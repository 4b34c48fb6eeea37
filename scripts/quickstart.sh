#!/usr/bin/env bash
# Sets up (Debian packages), builds Release into build/, then runs the main job: the benchmark
# of the 2v1 / 2v2 attack (greedy, script, rules, PPQ and the learned policies on the nets shipped in
# data/nets/, paired held-out episodes, Wilson intervals, McNemar p against greedy and the best
# baseline, robustness rows against other defenders, the paper's
# figures), which also writes a few episodes per policy as .rcg logs to build/rcg/ with a replay
# page beside each for the browser (build/rcg/index.html links them all), and a short demo
# episode written as a .rcg game log (build/demo.rcg) and its page (build/demo.html).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
"$root/build/bin/benchmark" --rcg-dir "$root/build/rcg"
"$root/build/bin/demo" --out "$root/build/demo.rcg"
"$root/build/bin/replay" "$root/build/demo.rcg"
