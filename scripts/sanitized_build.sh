#!/usr/bin/env bash
# The one instrumented build that the sanitize and fuzz stages share (build-asan): clang with ASan and
# UBSan everywhere (UB aborts, no recovery), the libraries also instrumented for libFuzzer's coverage,
# -O1 -g1 (line tables only). One build instead of a gcc ASan build plus a clang fuzz build keeps CI
# inside its time budget (measured here: sanitize + fuzz stages 1123 + 725 s with two builds,
# 811 + 167 s with this one).
#   usage: scripts/sanitized_build.sh [TARGET...]   (no targets: everything the build defines)
# Prints nothing of the configure step; the build folder is printed on stdout at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-asan
if ! command -v clang++ >/dev/null; then echo "sanitized_build: clang++ not found (scripts/install_deps.sh installs it)" >&2; exit 1; fi
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DADVOL_SANITIZE=ON -DADVOL_BUILD_FUZZERS=ON \
  -DADVOL_BUILD_TESTS=ON -DADVOL_BUILD_BENCH=OFF >/dev/null
if [[ $# -gt 0 ]]; then
  cmake --build "$build" -j"$(nproc)" --target "$@" >&2
else
  cmake --build "$build" -j"$(nproc)" >&2
fi
echo "$build"
