#!/usr/bin/env bash
# Build LAMMPS, FIBERFRIC and its tests with AddressSanitizer and
# UndefinedBehaviorSanitizer (LAMMPS too, so that the package's own memory
# errors are found in LAMMPS's data structures), then run the test suite.
# Exits non-zero on a build failure, a failed test or a sanitizer report.
#   tools/run-sanitizers.sh [ctest options]     e.g. tools/run-sanitizers.sh -LE physics
# Environment: FIBERFRIC_LAMMPS (2025 default, or 2021), FIBERFRIC_BUILD_DIR
# (default <repo>/build-asan-<release>). About 25 min on 2 cores from an
# empty ccache, not part of .ci/run (doc/sanitizers.md).
set -eu
. "$(dirname "$0")/common.sh"
case "${FIBERFRIC_BUILD_DIR}" in
  "$FIBERFRIC_REPO/build" | "$FIBERFRIC_REPO/build-2021")
    FIBERFRIC_BUILD_DIR=$FIBERFRIC_REPO/build-asan-$FIBERFRIC_LAMMPS ;;
esac
export FIBERFRIC_BUILD_DIR
san="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
args=()
if [ ! -f "$FIBERFRIC_BUILD_DIR/CMakeCache.txt" ]; then
  args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS=$san" "-DCMAKE_C_FLAGS=$san"
        "-DCMAKE_EXE_LINKER_FLAGS=$san" "-DCMAKE_SHARED_LINKER_FLAGS=$san"
        "-DCMAKE_MODULE_LINKER_FLAGS=$san")
fi
bash "$FIBERFRIC_REPO/tools/fiberfric-build.sh" "${args[@]}"

# Open MPI's and hwloc's own allocations that live until exit are not the
# package's: suppressed by library, nothing else
supp=$FIBERFRIC_BUILD_DIR/lsan.supp
printf 'leak:libmpi.so\nleak:libopen-pal.so\nleak:libopen-rte.so\nleak:libhwloc.so\nleak:libpmix.so\nleak:libevent\nleak:mca_\n' > "$supp"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:halt_on_error=1}
export LSAN_OPTIONS=suppressions=$supp:print_suppressions=0
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
FIBERFRIC_SKIP_BUILD=1 bash "$FIBERFRIC_REPO/tools/run-tests.sh" "$@"
