#!/usr/bin/env bash
# Checks how launch/fuzz_reports.sh sorts sanitizer reports: each case puts
# some reports in a campaign's reports/ folder, sorts them, and checks the
# status and which went to hdf5/. The reports in tests/fuzz/reports/ are kept
# from a run_history campaign (the first lines of each, up to its summary):
#   hdf5_overread          HDF5 reads past its own object-header image (H5Aexists)
#   hdf5_on_freed_string   the same site, on a string springbok freed in an earlier input
#   hdf5_on_freed_vector   H5Dread's copy, on a vector springbok had freed
#   hdf5_hang              libFuzzer's alarm in a loop of HDF5's global heap
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../../launch/fuzz_reports.sh"
kept="$here/reports"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0

# The kept report $1 turned by the sed script $2: a report that no campaign
# has given yet, for a rule that must catch it.
variant() { sed -e "$2" "$kept/$1.txt"; }

# check NAME READS_HDF5 STATUS IN_HDF5 REPORT...: sorts the REPORTs (files)
# and checks sort_reports' status and how many it moved to hdf5/.
check() {
  local name=$1 reads_hdf5=$2 status=$3 in_hdf5=$4 work="$scratch/$1" i=0 got=0 report
  shift 4
  mkdir -p "$work/reports" "$work/hdf5"
  for report in "$@"; do cp "$report" "$work/reports/job.$((i += 1))"; done
  sort_reports "$name" "$work" "$reads_hdf5" >"$work/out" || got=$?
  local moved
  moved=$(find "$work/hdf5" -type f | wc -l)
  if [ "$got" -ne "$status" ] || [ "$moved" -ne "$in_hdf5" ]; then
    printf 'FAILED %s: status %d (want %d), %d in hdf5/ (want %d)\n' "$name" "$got" "$status" "$moved" "$in_hdf5"
    sed 's/^/    /' "$work/out"
    failures=$((failures + 1))
  else
    printf 'ok     %s\n' "$name"
  fi
}

variant hdf5_overread 's#/work/main/#/home/user/springbok/#g' >"$scratch/in_a_springbok_folder"
# without its freed-by section: HDF5 overruns a buffer springbok still holds
variant hdf5_on_freed_string '/^freed by thread/,/^$/d' >"$scratch/on_live_string"
# without its HDF5 frames: the overrun is springbok's own read
variant hdf5_overread '/libhdf5/d' >"$scratch/in_springbok"

check hdf5s-own-fault 1 0 1 "$kept/hdf5_overread.txt"
check hdf5s-own-hang 1 0 1 "$kept/hdf5_hang.txt"
check checkout-named-springbok 1 0 1 "$scratch/in_a_springbok_folder"
check freed-block-at-a-site-seen-on-hdf5s-memory 1 0 2 "$kept/hdf5_overread.txt" "$kept/hdf5_on_freed_string.txt"
check freed-block-at-a-site-seen-nowhere-else 1 1 0 "$kept/hdf5_on_freed_string.txt"
check freed-block-at-another-site 1 1 1 "$kept/hdf5_overread.txt" "$kept/hdf5_on_freed_vector.txt"
check block-springbok-holds 1 1 1 "$kept/hdf5_overread.txt" "$scratch/on_live_string"
check fault-in-springbok 1 1 1 "$kept/hdf5_overread.txt" "$scratch/in_springbok"
check target-reading-no-hdf5 0 1 0 "$kept/hdf5_overread.txt"

[ "$failures" -eq 0 ]
