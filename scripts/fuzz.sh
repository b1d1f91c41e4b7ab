#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang, ASan and UBSan (scripts/sanitized_build.sh, the
# build the sanitize stage made, so after it nothing is compiled again), then runs each
# one for a bounded time from its committed seed corpus. Fails if any target crashes, leaks, hits
# undefined behaviour, hangs on one input or runs out of memory; the input is kept in
# build-asan/artifacts/ and its log in build-asan/logs/.
#   ADVOL_FUZZ_SECONDS   seconds per target (default 30)
#   ADVOL_FUZZ_TARGETS   space-separated subset (default: every tests/fuzz/fuzz_*.cpp)
#   ADVOL_FUZZ_PARALLEL  targets run at once (default: number of cores, at most 2)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${ADVOL_FUZZ_SECONDS:-30}
cores=$(nproc)
parallel=${ADVOL_FUZZ_PARALLEL:-$((cores < 2 ? cores : 2))}

if [[ -z ${ADVOL_FUZZ_TARGETS:-} ]]; then
  ADVOL_FUZZ_TARGETS=$(for f in tests/fuzz/fuzz_*.cpp; do basename "$f" .cpp; done | tr '\n' ' ')
fi
read -r -a targets <<<"$ADVOL_FUZZ_TARGETS"

build=$(bash scripts/sanitized_build.sh "${targets[@]}")

# The dictionary of a target: its format's keywords.
dict_of() {
  case $1 in
    fuzz_obj) echo obj ;; fuzz_off) echo off ;; fuzz_stl) echo stl ;; fuzz_ply) echo ply ;;
    fuzz_medit_surface | fuzz_tet_mesh) echo mesh ;; fuzz_tet_vtu) echo vtu ;; fuzz_tet_msh) echo msh ;;
    fuzz_config) echo json ;;
  esac
}

mkdir -p "$build/logs" "$build/artifacts" "$build/corpus"
run_one() {
  local target=$1 log="$build/logs/$1.log"
  local work="$build/corpus/$target" seeds="tests/fuzz/corpus/$target" dict
  dict="tests/fuzz/dict/$(dict_of "$target").dict"
  mkdir -p "$work"  # grows across local runs; the committed seeds are only read
  local args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1
              -artifact_prefix="$build/artifacts/$target-")
  [[ -f $dict ]] && args+=(-dict="$dict")
  if ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
      "$build/tests/fuzz/$target" "${args[@]}" "$work" "$seeds" >"$log" 2>&1; then
    echo "$target ok"
  else
    echo "$target FAILED"
  fi
}
export -f run_one dict_of
export build seconds

echo "fuzz: ${#targets[@]} targets, ${seconds} s each, ${parallel} at a time"
start=$SECONDS
results=$(printf '%s\n' "${targets[@]}" | xargs -P "$parallel" -I{} bash -c 'run_one {}')
echo "fuzz: ran in $((SECONDS - start)) s"

failed=0
printf '%-20s %8s %12s %8s %s\n' target result executions corpus "exec/s"
for target in "${targets[@]}"; do
  log="$build/logs/$target.log"
  # A crashed run prints only some of the stats: a missing one is shown as '?'.
  result=$(grep -E "^$target " <<<"$results" | awk '{print $2}' || true)
  execs=$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | awk '{print $2}' | tail -1 || true)
  rate=$(grep -Eo 'stat::average_exec_per_sec: *[0-9]+' "$log" | awk '{print $2}' | tail -1 || true)
  corpus=$(find "$build/corpus/$target" -type f | wc -l)
  printf '%-20s %8s %12s %8s %s\n' "$target" "$result" "${execs:-?}" "$corpus" "${rate:-?}"
  if [[ $result != ok ]]; then
    failed=1
    echo "---- $target: last lines of $log" >&2
    tail -n 40 "$log" >&2
  fi
done
exit $failed
