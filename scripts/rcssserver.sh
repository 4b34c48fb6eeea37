#!/usr/bin/env bash
# Builds the real RoboCup soccer server, rcssserver 19.0.0, from the unmodified source in
# ../shared/rcssserver/ (or $RCSS_SOURCE_TGZ) into build/rcssserver/ (the binary:
# build/rcssserver/bin/rcssserver, its shared libraries in build/rcssserver/lib/, found through
# its RPATH), once: a second run with the binary present does nothing.
# The project never requires the server; only the transfer benchmark and its integration test
# use it (they say so, and point here, where it is missing). Debian packages: see below (as root
# they are installed; otherwise the exact apt-get line is printed); libfl-dev holds FlexLexer.h,
# which flex only recommends.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out="$root/build/rcssserver"
if [ -x "$out/bin/rcssserver" ]; then
  echo "rcssserver: $out/bin/rcssserver is built"
  exit 0
fi
tgz=${RCSS_SOURCE_TGZ:-$root/../shared/rcssserver/rcssserver-19.0.0.tar.gz}
if [ ! -f "$tgz" ]; then
  echo "rcssserver: $tgz: no such file (set RCSS_SOURCE_TGZ to the rcssserver-19.0.0 source)" >&2
  exit 2
fi
"$root/scripts/deps.sh" --required build-essential cmake flex libfl-dev bison zlib1g-dev \
  libboost-system-dev libboost-filesystem-dev libboost-program-options-dev
work="$out.work"
rm -rf "$work"
mkdir -p "$work"
tar -xzf "$tgz" -C "$work"
src=$(find "$work" -maxdepth 1 -mindepth 1 -type d -name 'rcssserver*' | head -n 1)
[ -n "$src" ] || { echo "rcssserver: $tgz holds no rcssserver folder" >&2; exit 2; }
cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$work/prefix" \
  -DCMAKE_INSTALL_LIBDIR=lib '-DCMAKE_INSTALL_RPATH=$ORIGIN/../lib' >/dev/null
cmake --build "$work/build" -j "$(nproc)" >"$work/build.log" 2>&1 || {
  echo "rcssserver: the build failed; see $work/build.log" >&2
  exit 1
}
cmake --install "$work/build" >>"$work/build.log" 2>&1 || {
  echo "rcssserver: the install failed; see $work/build.log" >&2
  exit 1
}
[ -x "$work/prefix/bin/rcssserver" ] || {
  echo "rcssserver: the build made no bin/rcssserver; see $work/build.log" >&2
  exit 1
}
# it must start (its shared libraries found: it prints its banner and help, exit 1) before it
# replaces anything; its configuration goes to a fresh folder, never ~/.rcssserver
mkdir -p "$work/conf"
RCSS_CONF_DIR="$work/conf" "$work/prefix/bin/rcssserver" --help >"$work/version.txt" 2>&1 || true
grep -q "rcssserver-19" "$work/version.txt" || {
  echo "rcssserver: the built server does not start:" >&2
  head -n 3 "$work/version.txt" >&2
  exit 1
}
rm -rf "$out"
mv "$work/prefix" "$out"
rm -rf "$work"
echo "rcssserver: built $out/bin/rcssserver"
