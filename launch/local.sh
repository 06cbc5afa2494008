#!/usr/bin/env bash
# Runs springbok on N MPI ranks of this machine: rank 0 runs the GA, ranks
# 1..N-1 evaluate. Usage:
#   launch/local.sh N evolve --config launch/configs/default.toml --out run.h5
# Sets what Open MPI needs here: --allow-run-as-root for root, --oversubscribe
# when there are more ranks than cores, --bind-to none so a worker's OpenMP
# threads may use more than one core, the ob1 messaging layer over shared
# memory (the ranks are on one machine; choosing it skips probing for network
# libraries, 0.2 s of every launch), and no single-copy mechanism for shared
# memory (large messages were 2-3x faster without it on this kind of VM).
# OMP_NUM_THREADS defaults to the cores shared among the workers; when workers
# x threads exceed the cores, OMP_WAIT_POLICY=passive stops idle OpenMP threads
# spinning on the cores others need. SPRINGBOK_EXE picks another binary.
set -euo pipefail
if [ $# -lt 2 ] || ! [[ $1 =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 RANKS springbok-arguments..." >&2
  exit 2
fi
ranks=$1
shift
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
exe=${SPRINGBOK_EXE:-$root/build/springbok}
cores=$(nproc)
workers=$(( ranks > 1 ? ranks - 1 : 1 ))

export OMP_NUM_THREADS=${OMP_NUM_THREADS:-$(( cores / workers > 0 ? cores / workers : 1 ))}
if (( workers * OMP_NUM_THREADS > cores )); then
  export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
fi

flags=(-n "$ranks" --bind-to none --mca pml ob1 --mca btl_vader_single_copy_mechanism none -x OMP_NUM_THREADS)
[ -n "${OMP_WAIT_POLICY:-}" ] && flags+=(-x OMP_WAIT_POLICY)
[ "$(id -u)" -eq 0 ] && flags+=(--allow-run-as-root)
(( ranks > cores )) && flags+=(--oversubscribe)
exec mpirun "${flags[@]}" "$exe" "$@"
