#!/usr/bin/env bash
# Installs the Debian packages stormer builds with, when any is missing. As root it runs
# apt-get; otherwise it prints the exact apt-get line and exits non-zero.
# With `--required PKG...` it does the same for those packages instead of the build's. With
# `--optional PKG...` it installs those (as root), or, when not root, prints which are missing
# and exits 0: the tests that need them skip themselves.
set -euo pipefail
optional=0
if [ "${1:-}" = "--optional" ]; then
  optional=1
  shift
  packages=("$@")
elif [ "${1:-}" = "--required" ]; then
  shift
  packages=("$@")
else
  packages=(build-essential cmake libeigen3-dev libgtest-dev catch2 libcli11-dev nlohmann-json3-dev)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -eq 0 ]; then
  echo "deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
elif [ "$optional" -eq 1 ]; then
  echo "deps: optional Debian packages missing (the tests that need them will be skipped):" >&2
  echo "  apt-get update && apt-get install -y ${missing[*]}" >&2
else
  echo "deps: missing Debian packages; run as root:" >&2
  echo "  apt-get update && apt-get install -y ${missing[*]}" >&2
  exit 1
fi
