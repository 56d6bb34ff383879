#!/usr/bin/env bash
# Fetch the LAMMPS source release Debian packages (apt-get source lammps) into
# a cache folder, once. Prints the path of the LAMMPS tree on stdout.
# Usage: tools/get-lammps.sh [cache-dir]   (default: <repo>/.cache)
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
cache=${1:-${FIBERFRIC_CACHE:-$repo/.cache}}
mkdir -p "$cache"
tree=$(find "$cache" -maxdepth 1 -type d -name 'lammps-*' | sort | tail -n 1)
if [ -n "$tree" ] && [ -f "$tree/cmake/CMakeLists.txt" ]; then
  echo "$tree"
  exit 0
fi
has_src() { grep -rqsE '^(Types:.*deb-src|deb-src )' /etc/apt/sources.list /etc/apt/sources.list.d/; }
if ! has_src; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "No deb-src entry in /etc/apt; as root, run $0 or add one for your Debian suite." >&2
    exit 1
  fi
  . /etc/os-release
  suite=${VERSION_CODENAME:?cannot tell the Debian suite from /etc/os-release}
  cat > /etc/apt/sources.list.d/fiberfric-deb-src.sources <<SRC
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: $suite
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  echo "Added deb-src for $suite in /etc/apt/sources.list.d/fiberfric-deb-src.sources" >&2
  apt-get update -qq >&2
elif ! apt-cache showsrc lammps >/dev/null 2>&1; then
  [ "$(id -u)" -eq 0 ] && apt-get update -qq >&2
fi
(cd "$cache" && apt-get source -qq lammps >&2)
tree=$(find "$cache" -maxdepth 1 -type d -name 'lammps-*' | sort | tail -n 1)
[ -f "$tree/cmake/CMakeLists.txt" ] || { echo "apt-get source lammps gave no LAMMPS tree in $cache" >&2; exit 1; }
echo "$tree"
