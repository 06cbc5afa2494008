#!/bin/bash
# What recording a generation costs (its history rows, fsynced, and its
# checkpoint, written atomically) early and late in a long gait run: the
# median of the run's own /history/record_s over generations 5-15, 95-105,
# 995-1005 and 9,990-10,000, and the sizes of the run file and its history.
#   usage: bench/checkpoint_cost.sh [SPRINGBOK] [GENERATIONS]
set -euo pipefail
springbok=${1:-build/springbok}
generations=${2:-10000}
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$springbok" evolve --config "$here/tests/mpi/tiny_gait.toml" --generations "$generations" --threads 1 \
  --out "$out/run.h5" >/dev/null 2>&1
/usr/bin/python3 - "$out" "$generations" <<'PY'
import os, sys
import h5py, numpy as np
out, generations = sys.argv[1], int(sys.argv[2])
with h5py.File(os.path.join(out, "run.h5"), "r") as f:
    record = f["history/record_s"][:]
    evaluations = f["evaluations/id"].shape[0]
for centre in (10, 100, 1000, 10000):
    if centre > generations: break
    window = record[max(1, centre - 10):centre + 1]
    print(f"generation {centre:>6}: recording takes {1e3 * np.median(window):6.2f} ms (median of {len(window)})")
for name in ("run.h5", "run.history.h5"):
    print(f"{name}: {os.path.getsize(os.path.join(out, name)) / 1e6:.2f} MB")
print(f"evaluations recorded: {evaluations}")
PY
