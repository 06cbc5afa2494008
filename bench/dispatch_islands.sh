#!/bin/bash
# Worker utilisation with 8 islands of 30 evaluations per generation, the
# workers emulated by sleeping ranks (bench/dispatch_bench.cpp): the
# generation as one flat batch with a barrier after it, the islands in step
# (a barrier at every generation), and the islands advancing on their own.
# Modes alternate, three rounds; prints the median of each.
#   usage: bench/dispatch_islands.sh [WORKERS...]   (default: 16 64)
#   env:   GENERATIONS (40), EVALUATION_MS (10), BENCH (build/bench/springbok_dispatch_bench)
set -euo pipefail
bench=${BENCH:-build/bench/springbok_dispatch_bench}
generations=${GENERATIONS:-40}
ms=${EVALUATION_MS:-10}
workers=("$@")
[ ${#workers[@]} -gt 0 ] || workers=(16 64)
mpi=(mpirun --allow-run-as-root --oversubscribe --bind-to none --mca btl_vader_single_copy_mechanism none)
declare -A modes=(
  [flat]="--batch 240"
  [in_step]="--islands 8 --per-island 30 --in-step"
  [islands]="--islands 8 --per-island 30"
)
for w in "${workers[@]}"; do
  declare -A seen=()
  for round in 1 2 3; do
    for mode in flat in_step islands; do
      line=$("${mpi[@]}" -n $((w + 1)) "$bench" --evaluation-ms "$ms" --batches "$generations" ${modes[$mode]} | tail -1)
      seen[$mode]+="$line"$'\n'
    done
  done
  for mode in flat in_step islands; do
    printf '%s' "${seen[$mode]}" | /usr/bin/python3 -c '
import json, statistics, sys
runs = [json.loads(l) for l in sys.stdin if l.strip()]
u = sorted(r["worker_utilisation"] for r in runs)
master = statistics.median(r["master_cpu_share"] for r in runs)
print("%3d workers  %-8s utilisation median %5.1f%% (range %.1f-%.1f), master %.0f%% of a core"
      % (runs[0]["workers"], sys.argv[1], 100 * statistics.median(u), 100 * u[0], 100 * u[-1], 100 * master))
' "$mode"
  done
  unset seen
done
