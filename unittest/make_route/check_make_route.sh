#!/usr/bin/env bash
# The traditional make route on a copy of a LAMMPS tree's src/ (top-level
# files, fmt/ and MOLECULE/; no full "make mpi", which takes as long as the
# CMake build): tools/install-into-lammps.sh installs the package through
# LAMMPS's own "make yes-fiberfric", Install.sh writes fiber_lammps_version.h
# with the tree's release, every package source compiles there with the
# tree's flags for a serial/MPI build, and "-u" removes every file again.
# Usage: check_make_route.sh <lammps tree> <repo> <work dir> <mpicxx>
set -eu
tree=$1 repo=$2 work=$3 cxx=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work/src"
find "$tree/src" -maxdepth 1 -type f -exec cp {} "$work/src/" \;
cp -r "$tree/src/fmt" "$tree/src/MOLECULE" "$work/src/"
src=$work/src

bash "$repo/tools/install-into-lammps.sh" "$work" > "$work/install.log" 2>&1 ||
  { cat "$work/install.log"; fail "install-into-lammps.sh failed"; }
grep -q "Installing package fiberfric" "$work/install.log" || fail "make yes-fiberfric did not run"
expect=$(sh "$repo/src/FIBERFRIC/fiber_lammps_version.sh" "$tree/src/version.h" | sed -n 's/^#define FIBERFRIC_LAMMPS_VERSION //p')
got=$(sed -n 's/^#define FIBERFRIC_LAMMPS_VERSION //p' "$src/fiber_lammps_version.h" 2>/dev/null || true)
[ -n "$expect" ] && [ "$got" = "$expect" ] || fail "fiber_lammps_version.h says '$got', version.h '$expect'"
echo "installed: FIBERFRIC_LAMMPS_VERSION $got"

# the include paths Install.sh gave the package (Eigen) in Makefile.package
pkg_inc=$(sed -n 's/^PKG_INC =//p' "$src/Makefile.package")
case "$pkg_inc" in *-I/usr/include/eigen3*) ;; *) fail "Makefile.package has no Eigen include: $pkg_inc" ;; esac
n=0
for f in "$repo"/src/FIBERFRIC/*.cpp; do
  b=$(basename "$f")
  cmp -s "$f" "$src/$b" || fail "$b not installed in src/"
  # shellcheck disable=SC2086
  (cd "$src" && "$cxx" -std=c++17 -DLAMMPS_SMALLBIG -I. $pkg_inc -c "$b" -o "$work/${b%.cpp}.o") ||
    fail "$b does not compile in the make-route tree"
  n=$((n + 1))
done
echo "compiled $n package sources in the make-route tree"

bash "$repo/tools/install-into-lammps.sh" -u "$work" > "$work/uninstall.log" 2>&1 ||
  { cat "$work/uninstall.log"; fail "install-into-lammps.sh -u failed"; }
for f in "$repo"/src/FIBERFRIC/*.cpp "$repo"/src/FIBERFRIC/*.h fiber_lammps_version.h; do
  [ ! -e "$src/$(basename "$f")" ] || fail "$(basename "$f") left in src/ after uninstall"
done
[ ! -d "$src/FIBERFRIC" ] || fail "src/FIBERFRIC left after uninstall"
! grep -q eigen3 "$src/Makefile.package" || fail "the Eigen include left in Makefile.package after uninstall"
echo "make route: install, version header, $n compiles, uninstall all passed"
