#!/usr/bin/env bash
# Build everything (tools/fiberfric-build.sh), then run the whole test suite
# with CTest. Exits non-zero if the build or any test fails, or if no test is
# registered. Extra arguments go to ctest, e.g. tools/run-tests.sh -R cantilever
# Environment: FIBERFRIC_TEST_JOBS (default 2) parallel tests;
# FIBERFRIC_SKIP_BUILD=1 runs ctest on the existing build without rebuilding.
set -eu
. "$(dirname "$0")/common.sh"
if [ -z "${FIBERFRIC_SKIP_BUILD:-}" ]; then
  bash "$FIBERFRIC_REPO/tools/fiberfric-build.sh"
fi
[ -f "$FIBERFRIC_BUILD_DIR/CTestTestfile.cmake" ] || die "no CTest files in $FIBERFRIC_BUILD_DIR (not configured?)"
fiberfric_mpi_env
build=$FIBERFRIC_BUILD_DIR
say "running the test suite in $build (ctest -j ${FIBERFRIC_TEST_JOBS:-2})"
start=$(date +%s)
rc=0
(cd "$build" && ctest --output-on-failure --no-tests=error -j "${FIBERFRIC_TEST_JOBS:-2}" "$@") || rc=$?
if [ $rc -ne 0 ]; then
  say "TESTS FAILED (ctest exit $rc, $(( $(date +%s) - start )) s); log: $build/Testing/Temporary/LastTest.log"
  exit $rc
fi
say "all tests passed in $(( $(date +%s) - start )) s"
