#!/usr/bin/env bash
# Runs issue 7's benchmark suite on a machine with a CUDA GPU (docs/performance.md):
#   bench/run-all.sh BUILD_DIR OUT_DIR
# BUILD_DIR: a CUDA build (eglider, bench/eglider_bench) with its shared libraries bundled by
# scripts/bundle-runtime-libs.sh BUILD_DIR. Needs no network and no Debian packages; uses
# python3 for the summary and ncu (Nsight Compute) when present.
# Writes three files into OUT_DIR: bench.jsonl (one JSON line per workload, variant, backend and
# N), summary.md (the tables of docs/performance.md) and run-all.log (progress, nvidia-smi, raw
# ncu output, the eglider run outputs). Every stage has a time limit, and the whole run stops
# starting stages after RUN_ALL_BUDGET_S seconds (default 470): about 4-6 minutes on one H100.
# For a quick smoke test: RUN_ALL_BENCH_ARGS (extra eglider_bench options for every stage, e.g.
# "--sizes 1e3,1e4 --cpu-n 2000"), RUN_ALL_E2E_SAMPLES (default 1000000) and
# RUN_ALL_E2E_CPU_SAMPLES (default 100000; 0 skips the CPU run).
set -uo pipefail

usage="usage: run-all.sh BUILD_DIR OUT_DIR"
build_dir=$(cd "${1:?$usage}" && pwd) || exit 2
mkdir -p "${2:?$usage}" || exit 2
out_dir=$(cd "$2" && pwd)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
budget=${RUN_ALL_BUDGET_S:-470}
read -r -a extra_args <<<"${RUN_ALL_BENCH_ARGS:-}"
e2e_samples=${RUN_ALL_E2E_SAMPLES:-1000000}
e2e_cpu_samples=${RUN_ALL_E2E_CPU_SAMPLES:-100000}

export LD_LIBRARY_PATH="$build_dir/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
bench="$build_dir/bench/eglider_bench"
eglider="$build_dir/eglider"
summarize="$here/summarize.py"
jsonl="$out_dir/bench.jsonl"
log="$out_dir/run-all.log"
work=$(mktemp -d "${TMPDIR:-/tmp}/eglider-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT
: >"$jsonl"
: >"$log"
start=$(date +%s)
status=0

note() { echo "[run-all +$(($(date +%s) - start))s] $*" | tee -a "$log" >&2; }

# limit_for WANTED: the stage's limit, cut to what is left of the budget (0: skip the stage).
limit_for() {
  local left=$((budget - ($(date +%s) - start)))
  if [ "$left" -lt 15 ]; then echo 0; elif [ "$1" -lt "$left" ]; then echo "$1"; else echo "$left"; fi
}

skip_line() { # workload variant backend reason
  printf '{"workload":"%s","variant":"%s","backend":"%s","n":0,"skipped":"%s"}\n' \
    "$1" "$2" "$3" "$4" >>"$jsonl"
}

# stage NAME LIMIT_S BENCH_ARGS...: one eglider_bench process appending to bench.jsonl.
stage() {
  local name=$1 limit
  limit=$(limit_for "$2")
  shift 2
  if [ "$limit" -eq 0 ]; then
    note "$name: skipped, time budget spent"
    skip_line "$name" "*" "run-all" "time budget of ${budget} s spent"
    return
  fi
  note "$name (limit ${limit} s)"
  timeout --kill-after=10 "$limit" "$bench" --out "$jsonl" "$@" "${extra_args[@]}" 2>>"$log"
  local rc=$?
  if [ $rc -ne 0 ]; then
    note "$name: exit status $rc (124: stopped at its time limit; lines already written stay)"
    skip_line "$name" "*" "run-all" "stage exited with status $rc"
    status=1
  fi
}

for tool in "$bench" "$eglider"; do
  [ -x "$tool" ] || { note "missing $tool: build the bench targets first"; exit 2; }
done
{
  echo "== nvidia-smi"
  nvidia-smi --query-gpu=name,driver_version,memory.total,clocks.max.sm,clocks.sm,power.limit \
    --format=csv 2>&1
  echo "== commit (source tree): $(cd "$here/.." && git rev-parse HEAD 2>/dev/null || echo unknown)"
  echo "== host: $(nproc) CPUs; $(grep -m1 'model name' /proc/cpuinfo 2>/dev/null)"
} >>"$log" 2>&1

# The main sweeps. Each run of the largest N is calibrated to about 0.6 s (--target-seconds).
# Ordered by what a short budget should keep: the pure-compute ceiling, the product engine
# itself, divergence, the CPU peer, then the field paths and the other peers.
stage W1 40 --only W1
stage engine 60 --only engine --repeats 3
stage W3 50 --only W3
stage cpu 35 --only cpu
stage gravity 60 --only gravity --repeats 3 --campaigns "$here/../campaigns"
stage W2 130 --only W2
stage odeint 50 --only odeint

# The Python peer: vmap'd JAX RK4 and diffrax Dopri5 on W1's right-hand side (bench/peers/).
if python3 -c "import jax" >/dev/null 2>&1; then
  limit=$(limit_for 100)
  if [ "$limit" -gt 0 ]; then
    note "JAX peer (limit $limit s)"
    timeout --kill-after=10 "$limit" python3 "$here/peers/jax_ensemble.py" "$jsonl" \
      --budget-s $((limit - 20)) >"$work/jax.jsonl" 2>>"$log" || note "JAX peer: exit status $?"
    cat "$work/jax.jsonl" >>"$jsonl"
  else
    skip_line W1 "*" jax "time budget of ${budget} s spent"
  fi
else
  note "JAX not importable: no Python peer"
  skip_line W1 "*" jax "JAX not importable"
fi
stage W4 35 --only W4

# Static SASS of the bench kernels (FP64 and local-memory instruction counts, registers, stack).
if command -v cuobjdump >/dev/null 2>&1 && [ "$(limit_for 40)" -gt 0 ]; then
  note "static SASS counts (cuobjdump)"
  { echo "== cuobjdump --dump-resource-usage (bench kernels)"
    timeout 30 cuobjdump --dump-resource-usage "$bench" 2>&1 | grep -A1 bench_propagate_kernel
  } >>"$log"
  timeout 40 cuobjdump -sass "$bench" 2>>"$log" | python3 "$summarize" sass >>"$jsonl" \
    2>>"$log" || note "static SASS counts failed (see run-all.log)"
fi

# Nsight Compute: FP64 instruction counts of one launch per workload at N = 1e6 and 200 steps.
# The profiled launch is the first timed one (--launch-skip counts the warm-up; W3 also has the
# probe's two launches before it).
if command -v ncu >/dev/null 2>&1; then
  metrics=sm__sass_thread_inst_executed_op_dfma_pred_on.sum
  metrics+=,sm__sass_thread_inst_executed_op_dadd_pred_on.sum
  metrics+=,sm__sass_thread_inst_executed_op_dmul_pred_on.sum
  for spec in "W1 uniform/clustered 1" "W2 precise/study/clustered 1" \
    "W2 global-fp64/study/clustered 1" "W2 hw-linear/study/clustered 1" \
    "W3 precise/study/hover 3"; do
    read -r workload variant skip <<<"$spec"
    limit=$(limit_for 45)
    if [ "$limit" -eq 0 ]; then
      skip_line "$workload" "$variant" "ncu" "time budget spent"
      continue
    fi
    tag="$workload:$variant"
    file="$work/ncu-${workload}-${variant//\//_}"
    note "ncu $tag (limit $limit s)"
    timeout --kill-after=10 "$limit" ncu --clock-control none --metrics "$metrics" \
      --kernel-name regex:bench_propagate_kernel --launch-skip "$skip" --launch-count 1 \
      --csv --print-units base \
      "$bench" --only "$workload" --variant "$variant" --sizes 1e6 --warmup 1 --repeats 1 \
      --steps 200 --out "$file.jsonl" >"$file.txt" 2>&1
    rc=$?
    { echo "== ncu $tag (exit $rc)"; cat "$file.txt"; } >>"$log"
    if [ -s "$file.jsonl" ]; then
      python3 "$summarize" ncu "$tag" "$file.txt" "$file.jsonl" >>"$jsonl" 2>>"$log"
    else
      skip_line "$workload" "$variant" "ncu" "ncu exit $rc, no run recorded (see run-all.log)"
    fi
  done
else
  note "ncu not found: FP64 flops per step stay the hand counts of bench/flop_counts.h"
  skip_line "*" "*" "ncu" "ncu not found"
fi

# End to end: eglider run of the built-in default campaign (dopri5, one simulated day) at 1e6
# samples on the GPU, wall clock of the whole process; run 0 is a warm-up, then 3 timed. One CPU
# run at 1e5 samples for reference.
e2e_run() { # backend index samples
  local limit
  limit=$(limit_for 60)
  [ "$limit" -eq 0 ] && return
  local t0 t1 rc
  t0=$(date +%s.%N)
  timeout --kill-after=5 "$limit" "$eglider" run --backend "$1" --samples "$3" --json --quiet \
    --out "$work/e2e.h5" >"$work/e2e-$1-$2.json" 2>>"$log"
  rc=$?
  t1=$(date +%s.%N)
  echo "$1 $2 $rc $t0 $t1 $3" >>"$work/e2e-times.txt"
  { echo "== eglider run --backend $1 --samples $3 (run $2, exit $rc, results file $(du -h \
    "$work/e2e.h5" 2>/dev/null | cut -f1))"; cat "$work/e2e-$1-$2.json"; } >>"$log"
  rm -f "$work/e2e.h5"
}
note "end to end"
: >"$work/e2e-times.txt"
for i in 0 1 2 3; do e2e_run gpu "$i" "$e2e_samples"; done
[ "$e2e_cpu_samples" -gt 0 ] && e2e_run cpu 0 "$e2e_cpu_samples"
python3 "$summarize" e2e "$work/e2e-times.txt" "$work" >>"$jsonl" 2>>"$log" || status=1

note "summary"
if python3 "$summarize" summary "$jsonl" >"$out_dir/summary.md" 2>>"$log"; then
  cat "$out_dir/summary.md"
else
  note "summary failed (see run-all.log)"
  status=1
fi
note "done: $(grep -c . "$jsonl") JSON lines in $jsonl"
exit $status
