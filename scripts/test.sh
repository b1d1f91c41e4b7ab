#!/usr/bin/env bash
# Installs dependencies, builds advol and runs every test. This is README command (b) and what CI runs.
# Stages, in order: the Release build and its tests, then the ASan+UBSan build and its tests
# (scripts/sanitize.sh), then every fuzz target for a bounded time (scripts/fuzz.sh). Each stage's wall
# time is printed at the end. Locally, ADVOL_SKIP_SANITIZE=1 and ADVOL_SKIP_FUZZ=1 skip the last two.
set -euo pipefail
cd "$(dirname "$0")/.."
timings=()
stage() {
  local name=$1 start=$SECONDS
  shift
  echo "== stage $name"
  "$@"
  timings+=("$(printf '%-10s %5d s' "$name" $((SECONDS - start)))")
}
release() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j"$(nproc)"
  bash scripts/run_unit_tests.sh build
}
stage deps bash scripts/install_deps.sh
stage release release
[[ ${ADVOL_SKIP_SANITIZE:-0} == 1 ]] || stage sanitize bash scripts/sanitize.sh
[[ ${ADVOL_SKIP_FUZZ:-0} == 1 ]] || stage fuzz bash scripts/fuzz.sh
echo "== stage timings"
printf '%s\n' "${timings[@]}"
