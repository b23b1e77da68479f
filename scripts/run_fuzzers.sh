#!/usr/bin/env bash
# Builds the fuzz targets (fuzz/, libFuzzer with ASan and UBSan, clang) and runs each for SECONDS (default 180),
# two at a time, seeded with fuzz/corpus/<target> and fuzz/regressions/<target>, with fuzz/dict/ where a target
# has one. An input that breaks a target is written to fuzz/regressions/<target>/ (the test command replays them
# all); at the end each corpus is minimised back into fuzz/corpus/<target> (libFuzzer's -merge) and a report of
# executions per second, total executions and coverage (cov, ft) is printed and written to
# .ws/fuzz/report.txt. Exits non-zero when a target found a failing input.
# Usage: run_fuzzers.sh [SECONDS] [TARGET...]   (targets: yaml_loader urdf_loader ros_messages primitive_list rviz_messages)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

seconds="${1:-180}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(yaml_loader urdf_loader ros_messages primitive_list rviz_messages)
command -v clang++ >/dev/null || { echo "run_fuzzers.sh: clang++ is missing (apt-get install clang libclang-rt-dev)" >&2; exit 1; }

"$REPO/scripts/build.sh" >/dev/null
set +u
source "$WORKSPACE/devel/setup.bash"
set -u
BUILD="$WORKSPACE/fuzz"
log "building the fuzz targets (clang, -fsanitize=fuzzer,address,undefined)"
cmake -S "$REPO/fuzz" -B "$BUILD" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE= -DGAFRO_WORKSPACE_DEVEL="$WORKSPACE/devel" >/dev/null
cmake --build "$BUILD" -j"$JOBS" --target $(printf 'fuzz_%s ' "${targets[@]}") >/dev/null
python3 "$REPO/fuzz/make_seeds.py"

export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
# Leaks inside libraries that are not ours: scripts/sanitizers.supp.
export LSAN_OPTIONS="suppressions=$REPO/scripts/sanitizers.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
run_one() {  # target
  local t="$1" work="$BUILD/work/$1" dict=()
  mkdir -p "$work" "$REPO/fuzz/regressions/$t"
  case "$t" in
    yaml_loader|primitive_list) dict=(-dict="$REPO/fuzz/dict/yaml.dict") ;;
    urdf_loader) dict=(-dict="$REPO/fuzz/dict/urdf.dict") ;;
  esac
  "$BUILD/fuzz_$t" "$work" "$REPO/fuzz/corpus/$t" "$REPO/fuzz/regressions/$t" "${dict[@]}" -max_total_time="$seconds" \
    -rss_limit_mb=2048 -timeout=10 -max_len=65536 -print_final_stats=1 -artifact_prefix="$REPO/fuzz/regressions/$t/" \
    >"$BUILD/$t.log" 2>&1
}

pids=()
status=0
for t in "${targets[@]}"; do
  log "fuzzing $t for ${seconds} s"
  run_one "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$JOBS" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || status=1; done

report="$BUILD/report.txt"
: >"$report"
for t in "${targets[@]}"; do
  # The minimised corpus: every input of the run that adds coverage, back into the tree.
  mkdir -p "$BUILD/merged/$t"
  "$BUILD/fuzz_$t" -merge=1 "$BUILD/merged/$t" "$REPO/fuzz/corpus/$t" "$BUILD/work/$t" >/dev/null 2>&1 || true
  if [ -n "$(ls -A "$BUILD/merged/$t")" ]; then
    rm -rf "$REPO/fuzz/corpus/$t"
    mv "$BUILD/merged/$t" "$REPO/fuzz/corpus/$t"
  fi
  last=$(grep -E '^#[0-9]+' "$BUILD/$t.log" | tail -1)
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$BUILD/$t.log")
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$BUILD/$t.log")
  cov=$(echo "$last" | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
  ft=$(echo "$last" | sed -n 's/.*ft: \([0-9]*\).*/\1/p')
  found=$(grep -cE '^(==[0-9]+==ERROR|contract broken|SUMMARY: )' "$BUILD/$t.log" || true)
  printf '%-15s %8s s  %10s execs  %7s exec/s  cov %6s  ft %6s  corpus %4s  failures %s\n' "$t" "$seconds" "${runs:-?}" "${speed:-?}" \
    "${cov:-?}" "${ft:-?}" "$(ls "$REPO/fuzz/corpus/$t" | wc -l)" "$found" | tee -a "$report"
done
[ "$status" -eq 0 ] || echo "a target failed: its input is in fuzz/regressions/<target>/, its log in $BUILD/<target>.log" >&2
exit "$status"
