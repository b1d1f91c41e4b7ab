#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer: builds advol and its tests instrumented
# (scripts/sanitized_build.sh, shared with the fuzz stage), runs every unit test (which run the
# instrumented `advol` too) and one small end-to-end mesh run. Any sanitizer report fails the stage:
# UBSan halts on the first error, ASan checks leaks.
set -euo pipefail
cd "$(dirname "$0")/.."
export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1

# clang's -fsanitize=undefined includes float-cast-overflow (a double cast to an integer it does not
# fit, which the readers must never do); gcc's leaves it out.
build=$(bash scripts/sanitized_build.sh)
bash scripts/run_unit_tests.sh "$build"

# End to end: the bundled blob with the default config at a coarse edge length. Converged (0) or
# stopped by a limit or a stall (3), the written mesh must be valid.
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
code=0
"$build/advol" mesh data/blob.obj -o "$out/blob.mesh" --config configs/default.json \
  --set target_edge_length=0.15 --quiet >"$out/log.txt" 2>&1 || code=$?
cat "$out/log.txt"
if [[ $code -ne 0 && $code -ne 3 ]]; then echo "sanitize: advol mesh exited $code" >&2; exit 1; fi
"$build/advol" quality "$out/blob.mesh" --json >"$out/quality.json"
if ! grep -q '"inverted": 0,' "$out/quality.json" || ! grep -q '"degenerate": 0,' "$out/quality.json"; then
  echo "sanitize: the mesh has inverted or flat tets" >&2
  exit 1
fi
echo "sanitize: unit tests and end-to-end run clean"
