#!/usr/bin/env bash
# Fetch a LAMMPS source release from Debian's archive into the cache, once,
# and print the path of its tree on stdout.
#   tools/get-lammps.sh [2025|2021]   (default: $FIBERFRIC_LAMMPS, else 2025)
#     2025: LAMMPS 4 Feb 2025, source package lammps of Debian 13 (trixie)
#     2021: LAMMPS 29 Sep 2021 (update 2), source package lammps of Debian 12 (bookworm)
# The tree is the upstream (orig) tarball, checked against the SHA-256 of the
# suite's Sources index and unpacked into <cache>/lammps-<release>. apt runs
# with a private sources list and state folder under <cache>/apt, so the
# machine's own apt configuration is neither read for sources nor changed;
# no root needed. Environment: FIBERFRIC_CACHE (default <repo>/.cache).
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
release=${1:-${FIBERFRIC_LAMMPS:-2025}}
cache=${FIBERFRIC_CACHE:-$repo/.cache}
case $release in
  2025) suite=trixie ;;
  2021) suite=bookworm ;;
  *) echo "get-lammps.sh: unknown LAMMPS release '$release' (allowed: 2025, 2021)" >&2; exit 2 ;;
esac
tree=$cache/lammps-$release
if [ -f "$tree/cmake/CMakeLists.txt" ] && [ -f "$tree/src/version.h" ]; then
  echo "$tree"
  exit 0
fi

apt=$cache/apt
mkdir -p "$apt/lists/partial" "$apt/cache/archives/partial" "$apt/sources.list.d" "$apt/src"
cat > "$apt/sources.list" <<SRC
deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm main
deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian trixie main
SRC
aptopts=(-o "Dir::Etc::sourcelist=$apt/sources.list" -o "Dir::Etc::sourceparts=$apt/sources.list.d"
         -o "Dir::State::Lists=$apt/lists" -o "Dir::Cache=$apt/cache"
         -o "APT::Sandbox::User=$(id -un)" -o "Debug::NoLocking=1")
# the suite's Sources index, compressed or not as the machine's apt stores it
find_index() { ls "$apt/lists/"*"_dists_${suite}_main_source_Sources"* 2>/dev/null | head -n 1; }
index=$(find_index)
if [ -z "$index" ]; then
  echo "[get-lammps] reading Debian's source indexes (private apt state in $apt)" >&2
  apt-get "${aptopts[@]}" -qq update >&2 || { echo "get-lammps.sh: apt-get update failed" >&2; exit 1; }
fi
index=$(find_index)
[ -n "$index" ] || { echo "get-lammps.sh: no Sources index for $suite in $apt/lists" >&2; exit 1; }

# the lammps stanza of the suite: version, orig tarball name and SHA-256
read -r version orig sha < <(awk '
  /^Package: / { pkg = $2; ver = ""; insha = 0 }
  pkg == "lammps" && /^Version: / { ver = $2 }
  pkg == "lammps" && /^Checksums-Sha256:/ { insha = 1; next }
  pkg == "lammps" && insha && /^ / { if ($3 ~ /\.orig\.tar\./) { o = $3; s = $1 } next }
  pkg == "lammps" && insha { insha = 0 }
  pkg == "lammps" && /^$/ && ver != "" && o != "" { print ver, o, s; exit }
  END { if (pkg == "lammps" && ver != "" && o != "") print ver, o, s }' \
  < <(/usr/lib/apt/apt-helper cat-file "$index") | head -n 1)
[ -n "${orig:-}" ] || { echo "get-lammps.sh: no lammps source package in $suite" >&2; exit 1; }

cd "$apt/src"
if ! echo "$sha  $orig" | sha256sum -c --status 2>/dev/null; then
  echo "[get-lammps] downloading lammps $version ($suite): $orig" >&2
  # the .dsc of some revisions is missing from the archive; only the orig
  # tarball is needed, so a failed .dsc download is not fatal
  apt-get "${aptopts[@]}" -qq source --download-only "lammps=$version" >&2 || true
fi
echo "$sha  $orig" | sha256sum -c --status ||
  { echo "get-lammps.sh: $orig missing or its SHA-256 differs from the $suite index" >&2; exit 1; }

echo "[get-lammps] unpacking $orig into $tree" >&2
rm -rf "$tree.tmp"
mkdir -p "$tree.tmp"
tar -xf "$orig" -C "$tree.tmp" --strip-components=1
[ -f "$tree.tmp/cmake/CMakeLists.txt" ] || { echo "get-lammps.sh: $orig holds no LAMMPS tree" >&2; exit 1; }
rm -rf "$tree"
mv "$tree.tmp" "$tree"
echo "$tree"
