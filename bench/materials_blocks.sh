#!/usr/bin/env bash
# Simulated robot-seconds per wall second of a materials population on solid
# N x N x N blocks (N = 3, 6, 10), 64 genomes through the evolution path on one
# core (bench/configs/materials_block_N.toml). Runs the springbok binary given
# (default: build/springbok), so that two builds can be compared side by side:
#   bench/materials_blocks.sh [BINARY ...]
# prints one line per binary and block: evaluations/s and robot-seconds/s.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
binaries=("$@")
[ ${#binaries[@]} -eq 0 ] && binaries=("$root/build/springbok")
simulated=1.5  # settle + duration of the configs [s]
for n in 3 6 10; do
  for bin in "${binaries[@]}"; do
    # a build that refuses the block (an older one caps the cells) says why, and the rest go on
    if ! out=$("$bin" evolve --config "$root/bench/configs/materials_block_$n.toml" --threads 1 2>&1); then
      echo "block ${n}^3  refused: $(tail -1 <<<"$out")  $bin"
      continue
    fi
    line=$(grep -m1 -E '^gen 0/0 +64 evaluations' <<<"$out")
    rate=$(sed -E 's/.* ([0-9.]+) eval\/s.*/\1/' <<<"$line")
    echo "block ${n}^3  $(awk -v r="$rate" -v s="$simulated" 'BEGIN { printf "%8.1f evaluations/s  %8.1f robot-s/s", r, r * s }')  $bin"
  done
done
