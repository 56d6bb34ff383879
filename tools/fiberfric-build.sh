#!/usr/bin/env bash
# Build LAMMPS with the FIBERFRIC package: install missing Debian packages,
# fetch the LAMMPS release (tools/get-lammps.sh) unless a tree is given,
# configure the build folder (first time, or when CMake arguments are given)
# and build with all cores. Extra arguments go to the CMake configure step, e.g.
#   tools/fiberfric-build.sh -DLAMMPS_SOURCE_DIR=$HOME/lammps
# Environment: FIBERFRIC_LAMMPS (2025, the default, or 2021: which Debian
# LAMMPS release), FIBERFRIC_BUILD_DIR (default <repo>/build, or
# <repo>/build-2021 for FIBERFRIC_LAMMPS=2021), FIBERFRIC_JOBS
# (default: all cores), FIBERFRIC_SKIP_DEPS=1 skips the package check,
# FIBERFRIC_BUILD_LOCK (default /tmp/fiberfric-build.lock) serialises builds.
set -eu
. "$(dirname "$0")/common.sh"
repo=$FIBERFRIC_REPO
build=$FIBERFRIC_BUILD_DIR

# one build at a time in a build folder (run-main and run-tests may race)
lock=${FIBERFRIC_BUILD_LOCK:-/tmp/fiberfric-build.lock}
if [ -z "${FIBERFRIC_BUILD_LOCKED:-}" ] && command -v flock >/dev/null 2>&1 \
   && touch "$lock" 2>/dev/null; then
  export FIBERFRIC_BUILD_LOCKED=1
  exec flock "$lock" bash "$0" "$@"
fi

if [ -z "${FIBERFRIC_SKIP_DEPS:-}" ]; then
  say "checking Debian packages (tools/install-deps.sh)"
  bash "$repo/tools/install-deps.sh" || die "missing build dependencies (see above)"
fi
for t in cmake g++ mpicxx; do
  command -v $t >/dev/null 2>&1 || die "$t not found; run tools/install-deps.sh as root"
done

start=$(date +%s)
if [ ! -f "$build/CMakeCache.txt" ] || [ $# -gt 0 ]; then
  case " $* " in
    *" -DLAMMPS_SOURCE_DIR="*) tree_args=() ;;
    *)
      tree=$(bash "$repo/tools/get-lammps.sh" "$FIBERFRIC_LAMMPS") || die "could not fetch LAMMPS $FIBERFRIC_LAMMPS"
      tree_args=(-DFIBERFRIC_LAMMPS="$FIBERFRIC_LAMMPS" -DLAMMPS_SOURCE_DIR="$tree") ;;
  esac
  say "configuring $build (LAMMPS ${FIBERFRIC_LAMMPS}: ${tree:-given by -DLAMMPS_SOURCE_DIR})"
  cmake -S "$repo" -B "$build" "${tree_args[@]}" "$@" || die "CMake configure failed"
fi
say "building in $build with $FIBERFRIC_JOBS jobs"
cmake --build "$build" -j "$FIBERFRIC_JOBS" || die "build failed"
[ -x "$build/lmp" ] || die "build finished but $build/lmp is missing"
say "build done in $(( $(date +%s) - start )) s: $build/lmp"
