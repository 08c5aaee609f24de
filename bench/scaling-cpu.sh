#!/usr/bin/env bash
# CPU strong scaling of one streamed campaign over MPI ranks (docs/scaling.md): the same samples
# and seed with mpirun -np 1, 2, ... (one CPU thread per rank), and one process with as many
# threads for comparison. Prints samples/s and the speedup over one rank, and checks that every
# run wrote the same /samples (h5diff).
#   bench/scaling-cpu.sh [BUILD_DIR] [CAMPAIGN] [SAMPLES] [RANKS...]
set -euo pipefail
build=${1:-build-cpu}
campaign=${2:-campaigns/default.toml}
samples=${3:-20000}
shift $(( $# < 3 ? $# : 3 )) || true
ranks=("$@")
[ ${#ranks[@]} -gt 0 ] || ranks=(1 2)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # prints samples/s of one run from its --json
  "$@" --json | python3 -c 'import json, sys; print(json.load(sys.stdin)["samples_per_s"])'
}
common=(run "$campaign" --samples "$samples" --chunk-samples 1024 --no-report --quiet)
echo "campaign $campaign, $samples samples, $(nproc) cores"
printf "%-26s %14s %8s\n" "run" "samples/s" "speedup"
base=""
for k in "${ranks[@]}"; do
  rate=$(run mpirun --oversubscribe -np "$k" "$build/eglider" "${common[@]}" --threads 1 \
         --out "$out/ranks_$k.h5")
  base=${base:-$rate}
  printf "%-26s %14.1f %8.2f\n" "mpirun -np $k, 1 thread" "$rate" "$(python3 -c "print($rate / $base)")"
  rate=$(run "$build/eglider" "${common[@]}" --threads "$k" --out "$out/threads_$k.h5")
  printf "%-26s %14.1f %8.2f\n" "1 process, $k threads" "$rate" "$(python3 -c "print($rate / $base)")"
  h5diff -q "$out/ranks_${ranks[0]}.h5" "$out/ranks_$k.h5" /samples /samples
  h5diff -q "$out/ranks_${ranks[0]}.h5" "$out/threads_$k.h5" /samples /samples
done
echo "every run wrote the same /samples"
