#!/usr/bin/env bash
# One run split over J jobs on this machine, each job a master with its own
# workers (launch/local.sh R) evolving one group of the islands; the jobs'
# migrants go through PREFIX.migrants/, each job writes PREFIX.gG.h5. Usage:
#   launch/split_local.sh J R CONFIG.toml PREFIX [evolve options]
#   launch/split_local.sh 2 2 launch/configs/gait.toml split --generations 40
# A job whose run file is there already resumes from it (the others' migrant
# files are read again), so the same command goes on after a job died.
# `springbok inspect PREFIX.g*.h5` reads the jobs' files as one run. Extra
# options go to every job (--async-migration: take what has come, never wait).
# Exits with the first failing job's status, 0 when all end well.
set -euo pipefail
if [ $# -lt 4 ] || ! [[ $1 =~ ^[1-9][0-9]*$ && $2 =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 JOBS RANKS-PER-JOB CONFIG.toml PREFIX [evolve options]" >&2
  exit 2
fi
jobs=$1 ranks=$2 config=$3 prefix=$4
shift 4
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# the jobs share the machine's cores
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}

pids=()
for ((g = 0; g < jobs; g++)); do
  run=$prefix.g$g.h5
  if [ -e "$run" ]; then
    args=(--resume "$run")
  else
    args=(--config "$config" --out "$run" --group "$g/$jobs" --migrants "$prefix.migrants")
  fi
  "$here/local.sh" "$ranks" evolve "${args[@]}" "$@" >"$prefix.g$g.log" 2>&1 &
  pids+=($!)
done
code=0
for ((g = 0; g < jobs; g++)); do
  status=0
  wait "${pids[$g]}" || status=$?
  if [ "$status" -ne 0 ]; then
    echo "job $g of $jobs ended with $status: see $prefix.g$g.log" >&2
    [ "$code" -ne 0 ] || code=$status
  fi
done
exit "$code"
