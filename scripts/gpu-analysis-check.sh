#!/usr/bin/env bash
# On a machine with a CUDA GPU: times the analyses the GPU serves (zero-velocity maps at
# 2048 x 2048, a 1024 x 1024 basin of the default hover point) against the CPU fallback on the
# same machine, writing each command's JSON to OUT_DIR.
set -euo pipefail
build_dir=${1:?usage: gpu-analysis-check.sh BUILD_DIR OUT_DIR}
out_dir=${2:?usage: gpu-analysis-check.sh BUILD_DIR OUT_DIR}
mkdir -p "$out_dir"
export LD_LIBRARY_PATH="$(cd "$build_dir" && pwd)/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
eglider="$build_dir/eglider"
qm=-6.56417e-5
for backend in gpu cpu; do
  for run in 1 2 3; do
    "$eglider" zvc campaigns/default.toml --qm "$qm" --resolution 2048,2048 --backend "$backend" \
      --json > "$out_dir/zvc-$backend-$run.json"
    grep -E '"(backend|device|runtime_s)"' "$out_dir/zvc-$backend-$run.json" | tr -d '\n'
    echo
  done
done
sed -e 's/^resolution = .*/resolution = [1024, 1024]/' campaigns/basin-default.toml \
  > "$out_dir/basin-1024.toml"
for backend in gpu cpu; do
  "$eglider" run "$out_dir/basin-1024.toml" --backend "$backend" --json --no-report \
    --out "$out_dir/basin-1024-$backend.h5" > "$out_dir/basin-1024-$backend.json" 2>/dev/null ||
    "$eglider" run "$out_dir/basin-1024.toml" --backend "$backend" --json \
      --out "$out_dir/basin-1024-$backend.h5" > "$out_dir/basin-1024-$backend.json"
  grep -E '"(backend|runtime_s|held|other|left_field)"' "$out_dir/basin-1024-$backend.json" |
    tr -d '\n'
  echo
done
python3 - "$out_dir" <<'PY' || true
import json, sys
d = sys.argv[1]
g = json.load(open(f"{d}/basin-1024-gpu.json"))["basin"]["classes"]
c = json.load(open(f"{d}/basin-1024-cpu.json"))["basin"]["classes"]
print("basin classes gpu", g, "cpu", c)
PY
