#!/usr/bin/env bash
# Sets up (Debian packages), builds Release into build/, then runs the main job: the benchmark
# (simulator throughput; every learned move against its hand-coded baseline on the nets shipped
# in data/nets/; the seconds fresh nets take to learn each move) and a short demo episode
# written as a .rcg game log (build/demo.rcg).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
"$root/build/bin/benchmark" --sim --skill all --train all
"$root/build/bin/demo" --out "$root/build/demo.rcg"
