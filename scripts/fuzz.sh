#!/usr/bin/env bash
# Runs eglider's fuzz targets (docs/fuzzing.md) for SECONDS each and prints, per target, the
# executions, the rate and what was found.
#   scripts/fuzz.sh SECONDS [TARGET...]     targets: campaign native_field openpmd csv_field results
#                                           native_field_structured openpmd_structured
#                                           results_structured
# Environment: FUZZ_BUILD_DIR (default build-fuzz; configured with clang++-14 if absent),
# FUZZ_PARALLEL (targets run at once, default 1), FUZZ_RUNS (stop a target after this many
# executions, default unbounded), FUZZ_KEEP_GOING=1 (libFuzzer's fork mode: record every crash,
# hang and out-of-memory input and carry on, rather than stop at the first; the HDF5 targets need
# it, see docs/fuzzing.md). The corpus of each target grows in FUZZ_BUILD_DIR/fuzz/corpus/;
# crash, timeout, leak and out-of-memory reproducers land in FUZZ_BUILD_DIR/fuzz/artefacts/TARGET/
# and logs in FUZZ_BUILD_DIR/fuzz/logs/. Exit status 1 when any target found something.
set -euo pipefail

all_targets=(campaign native_field openpmd csv_field results native_field_structured
  openpmd_structured results_structured)
if [ $# -lt 1 ] || ! [[ "$1" =~ ^[0-9]+$ ]]; then
  echo "usage: scripts/fuzz.sh SECONDS [TARGET...] (targets: ${all_targets[*]})" >&2
  exit 2
fi
seconds=$1
shift
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
  if [[ " ${all_targets[*]} " != *" $t "* ]]; then
    echo "fuzz.sh: unknown target '$t' (targets: ${all_targets[*]})" >&2
    exit 2
  fi
done

root=$(cd "$(dirname "$0")/.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
parallel=${FUZZ_PARALLEL:-1}
runs=${FUZZ_RUNS:--1}
keep_going=()
if [ "${FUZZ_KEEP_GOING:-0}" = 1 ]; then
  keep_going=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
fi

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=clang-14 \
    -DCMAKE_CXX_COMPILER=clang++-14 -DEGLIDER_FUZZ=ON -DEGLIDER_CUDA=OFF
fi
cmake --build "$build" --target eglider_fuzz -j "$(nproc)"
ctest --test-dir "$build" -R '^fuzz:seeds$' --output-on-failure >/dev/null

fuzz="$build/fuzz"
mapfile -t options < "$root/tests/fuzz/libfuzzer.options"
export LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1"
# Sizes past ASan's limit (1 TiB) come back as a null pointer, which HDF5 checks, rather than
# aborting: corrupt HDF5 metadata asks for such sizes inside the library.
export ASAN_OPTIONS="allocator_may_return_null=1"

run_target() {
  local t=$1
  # The counts printed are this run's: earlier reproducers of the target are removed.
  rm -rf "$fuzz/artefacts/$t"
  mkdir -p "$fuzz/corpus/$t" "$fuzz/artefacts/$t" "$fuzz/logs"
  local status=0 start
  start=$(date +%s)
  "$build/tests/fuzz/fuzz_$t" "${options[@]}" "${keep_going[@]}" -max_total_time="$seconds" -runs="$runs" \
    -artifact_prefix="$fuzz/artefacts/$t/" "$fuzz/corpus/$t" "$fuzz/seeds/$t" \
    >"$fuzz/logs/$t.log" 2>&1 || status=$?
  echo "$status $(($(date +%s) - start))" >"$fuzz/logs/$t.status"
}

started=$(date +%s)
running=0
for t in "${targets[@]}"; do
  run_target "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait

count() { find "$fuzz/artefacts/$1" -maxdepth 1 -name "$2-*" | wc -l; }
stat() { sed -n "s/^stat::$2: *//p" "$fuzz/logs/$1.log" | tail -1; }
# Fork mode prints no final stats: the executions are the last "#N: cov: ..." line's N.
executions() {
  local n
  n=$(stat "$1" number_of_executed_units)
  [ -n "$n" ] || n=$(sed -n 's/^#\([0-9]*\): cov:.*/\1/p' "$fuzz/logs/$1.log" | tail -1)
  echo "${n:-0}"
}
found=0
printf '%-24s %12s %8s %8s %8s %6s %6s %5s %5s\n' target executions exec/s seconds crashes \
  hangs leaks ooms exit
for t in "${targets[@]}"; do
  crashes=$(count "$t" crash)
  hangs=$(count "$t" timeout)
  leaks=$(count "$t" leak)
  ooms=$(count "$t" oom)
  read -r status elapsed <"$fuzz/logs/$t.status"
  printf '%-24s %12s %8s %8s %8s %6s %6s %5s %5s\n' "$t" "$(executions "$t")" \
    "$(($(executions "$t") / (elapsed > 0 ? elapsed : 1)))" "$elapsed" \
    "$crashes" "$hangs" "$leaks" "$ooms" "$status"
  if [ "$status" != 0 ] || [ $((crashes + hangs + leaks + ooms)) -gt 0 ]; then
    found=1
  fi
done
echo "wall time $(($(date +%s) - started)) s; reproducers in $fuzz/artefacts/, logs in $fuzz/logs/"
exit $found
