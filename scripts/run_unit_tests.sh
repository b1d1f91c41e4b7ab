#!/usr/bin/env bash
# Runs the Catch2 tests of one build folder: through ctest (in parallel), unless ctest's list of tests
# does not match Catch's. catch_discover_tests splits test names at some characters (a ']' in a name
# merges every later test into one ctest entry that runs none of them), and then the binary is run
# directly, so that no test is silently skipped.
#   usage: scripts/run_unit_tests.sh BUILD_DIR
set -euo pipefail
build=$1
binary="$build/tests/advol_tests"
catch_count=$("$binary" --list-test-names-only | grep -c . || true)
ctest_count=$(ctest --test-dir "$build" -N | grep -cE '^ *Test +#' || true)
if [[ $catch_count == "$ctest_count" ]]; then
  ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
else
  echo "run_unit_tests: ctest lists $ctest_count tests but Catch has $catch_count (a test name that" \
       "catch_discover_tests cannot split?): running $binary directly" >&2
  "$binary"
fi
