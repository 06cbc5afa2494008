#!/usr/bin/env bash
# The cost of one morphology evaluation against grid size: generation 0 (64
# random genomes) of each encoding on N x N x N grids, N = 3 to 10, one core
# (bench/configs/morphology_grid.toml, with the grid and encoding set here).
#   bench/morphology_grids.sh [BINARY]     (default: build/springbok)
# prints one line per encoding and grid: evaluations/s and ms per evaluation
# (the median and the 95th percentile of the generation).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${1:-$root/build/springbok}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-8s %-9s %12s %10s %10s\n' encoding grid "evals/s" "p50 ms" "p95 ms"
for encoding in direct spheres cppn; do
  for n in 3 4 5 6 8 10; do
    config="$work/$encoding-$n.toml"
    extra=""
    # spheres of the default radii (0.9 to 2.5 cells) would paint a small body
    # on a large grid: their largest radius grows with the grid, 2.5 at N = 6
    [ "$encoding" = spheres ] && extra="\\nradius = [0.9, $(awk -v n="$n" 'BEGIN { r = 2.5 * n / 6; printf "%.3f", (r > 1 ? r : 1) }')]"
    sed -e "s/^encoding = .*/encoding = \"$encoding\"$extra/" -e "s/^grid = .*/grid = [$n, $n, $n]/" \
      "$root/bench/configs/morphology_grid.toml" >"$config"
    out=$("$bin" evolve --config "$config" --threads 1 2>&1)
    line=$(grep -m1 -E '^gen 0/0 +64 evaluations' <<<"$out")
    rate=$(sed -E 's/.* ([0-9.]+) eval\/s.*/\1/' <<<"$line")
    p50=$(sed -E 's/.*p50 ([0-9.]+) ms.*/\1/' <<<"$line")
    p95=$(sed -E 's/.*p95 ([0-9.]+) ms.*/\1/' <<<"$line")
    printf '%-8s %-9s %12s %10s %10s\n' "$encoding" "${n}x${n}x${n}" "$rate" "$p50" "$p95"
  done
done
