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
# Open MPI's own allocations that live until exit are not the package's:
# suppressed by library; so is the command object LAMMPS's Input leaks when
# a command raises an error (command_creator's allocation only; the tests
# raise many errors on purpose). The slow unwinder on every allocation gives leak
# reports full stacks (Open MPI's libraries are built without frame
# pointers), so that only stacks through those libraries are suppressed.
# The build needs the same options: it runs every test executable once to
# list its tests.
mkdir -p "$FIBERFRIC_BUILD_DIR"
supp=$FIBERFRIC_BUILD_DIR/lsan.supp
printf '%s\n' 'leak:libmpi.so' 'leak:libopen-pal.so' 'leak:libopen-rte.so' 'leak:libhwloc.so' \
  'leak:libpmix.so' 'leak:libevent' 'leak:command_creator' > "$supp"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:fast_unwind_on_malloc=0}
export LSAN_OPTIONS=suppressions=$supp:print_suppressions=0
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
bash "$FIBERFRIC_REPO/tools/fiberfric-build.sh" "${args[@]}"
FIBERFRIC_SKIP_BUILD=1 bash "$FIBERFRIC_REPO/tools/run-tests.sh" "$@"
