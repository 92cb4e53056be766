#!/usr/bin/env bash
# Instructions per step of the native closed loop through FMI 2.0, through FMI 3.0 and of the
# direct loop, counted by valgrind's callgrind over one run of each. Unlike times, the counts
# are the same on a busy machine as on an idle one, so their ratios show the FMI layer's cost
# without noise.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bench=$(cargo bench --no-run --bench closed_loop 2>&1 | sed -n 's/.*Executable .*(\(.*\))$/\1/p')
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
count() {
  valgrind --tool=callgrind --callgrind-out-file="$scratch/$1.out" \
    --toggle-collect="closed_loop::$1_loop" "$bench" once > "$scratch/$1.table" 2> "$scratch/$1.log"
  sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$scratch/$1.log"
}
fmi2=$(count fmi)
fmi3=$(count fmi3)
direct=$(count direct)
steps=$(sed -n 's/^| steps in one run of each loop | \([0-9]*\) |$/\1/p' "$scratch/fmi.table")
echo "| measurement | value |"
echo "|---|---|"
awk -v f2="$fmi2" -v f3="$fmi3" -v d="$direct" -v n="$steps" 'BEGIN {
  printf "| instructions per step through the FMI 2.0 C ABI (callgrind) | %.0f |\n", f2 / n
  printf "| instructions per step through the FMI 3.0 C ABI (callgrind) | %.0f |\n", f3 / n
  printf "| instructions per step of the direct loop | %.0f |\n", d / n
  printf "| ratio of instructions FMI 2.0 / direct | %.2f |\n", f2 / d
  printf "| ratio of instructions FMI 3.0 / direct | %.2f |\n", f3 / d
}'
