#!/usr/bin/env bash
# Install FIBERFRIC into a LAMMPS source tree for the traditional make build:
# copies src/FIBERFRIC (without the plugin/ subfolder) into <lammps>/src/FIBERFRIC,
# replacing an older copy, then runs "make yes-fiberfric" there (LAMMPS's own
# rule, which runs FIBERFRIC/Install.sh 1), and "make yes-molecule" if MOLECULE
# is not installed yet (fibers need bonds and angles).
# Usage: tools/install-into-lammps.sh [-u] <lammps tree or its src/>
#   -u   uninstall: "make no-fiberfric" and remove <lammps>/src/FIBERFRIC
# Then build as usual: cd <lammps>/src && make mpi   (or make serial)
set -eu
. "$(dirname "$0")/common.sh"
uninstall=0
if [ "${1:-}" = "-u" ]; then uninstall=1; shift; fi
[ $# -eq 1 ] || die "usage: $0 [-u] <lammps tree or lammps/src>"
tree=$(cd "$1" && pwd) || die "no such folder: $1"
if [ -f "$tree/src/Makefile" ] && [ -f "$tree/src/version.h" ]; then src=$tree/src
elif [ -f "$tree/Makefile" ] && [ -f "$tree/version.h" ]; then src=$tree
else die "$tree is not a LAMMPS tree (no src/Makefile and src/version.h)"; fi
command -v make >/dev/null 2>&1 || die "make not found (Debian package make)"

if [ $uninstall -eq 1 ]; then
  if [ -d "$src/FIBERFRIC" ]; then
    make -C "$src" no-fiberfric
    rm -rf "$src/FIBERFRIC"
  fi
  say "FIBERFRIC removed from $src"
  exit 0
fi

pkg=$FIBERFRIC_REPO/src/FIBERFRIC
# an older copy: uninstall its files first, so styles dropped since are removed
if [ -d "$src/FIBERFRIC" ]; then
  make -C "$src" no-fiberfric >/dev/null
  rm -rf "$src/FIBERFRIC"
fi
mkdir "$src/FIBERFRIC"
find "$pkg" -maxdepth 1 -type f -exec cp {} "$src/FIBERFRIC/" \;
[ -e "$src/atom_vec_angle.h" ] || make -C "$src" yes-molecule
make -C "$src" yes-fiberfric
say "FIBERFRIC installed in $src; build with: cd $src && make mpi   (or make serial)"
