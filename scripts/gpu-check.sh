#!/usr/bin/env bash
# On a machine with a CUDA GPU: runs the GPU tests, then the same tests under compute-sanitizer
# (memcheck, racecheck, initcheck; each bounded by SANITIZER_TIMEOUT_S, default 900 s), writing
# logs to OUT_DIR.
set -uo pipefail
build_dir=${1:?usage: gpu-check.sh BUILD_DIR OUT_DIR}
out_dir=${2:?usage: gpu-check.sh BUILD_DIR OUT_DIR}
mkdir -p "$out_dir"
export LD_LIBRARY_PATH="$(cd "$build_dir" && pwd)/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
status=0
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv | tee "$out_dir/gpu.txt"
ctest --test-dir "$build_dir" -L gpu --output-on-failure 2>&1 | tee "$out_dir/ctest-gpu.log" \
  || status=1
# The test binary itself prints the measured CPU-GPU differences and texture errors.
"$build_dir/tests/gpu/gpu_tests" --durations yes > "$out_dir/gpu-tests.log" 2>&1 || status=1
grep -E "^(GPU tests on|rk4|dopri5|texture|pic-like)" "$out_dir/gpu-tests.log"
for tool in memcheck racecheck initcheck; do
  timeout "${SANITIZER_TIMEOUT_S:-900}" \
    compute-sanitizer --tool "$tool" --error-exitcode 99 "$build_dir/tests/gpu/gpu_tests" \
    > "$out_dir/sanitizer-$tool.log" 2>&1 || status=1
  tail -n 3 "$out_dir/sanitizer-$tool.log"
done
exit $status
