#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz/ with clang (AddressSanitizer and
# UndefinedBehaviorSanitizer over all of springbok's code) into build-asan/
# (launch/asan_build.sh), then, by default (the test command), replays each
# target's committed corpus: its seeds and the regression inputs of earlier
# findings, each input once, in a fixed order, so the result is the same on
# every machine and every run. Random fuzzing is for campaigns: FUZZ_SECONDS
# each target for that long, or FUZZ_RUNS inputs each (FUZZ_JOBS processes
# side by side); FUZZ_TARGETS picks some of them. Prints one line per target
# with the inputs it ran, and fails when a target finds a crash, a leak,
# undefined behaviour, a timeout or a broken invariant, naming the input that
# did it (kept in build-asan/fuzz-run/<target>/findings/). The inputs a
# campaign adds go to build-asan/fuzz-run/<target>/corpus/, never to the
# committed seeds. FUZZ_RESORT=1 sorts a finished campaign's reports again.
#
# The HDF5 library is not instrumented, and mutated files crash or hang it
# inside its own code (its global heap, its metadata cache): in a campaign
# such a finding of the HDF5 targets is set aside in fuzz-run/<target>/hdf5/
# and counted, and the target goes on; only findings in springbok's code fail
# the run. The memory HDF5 loses on a damaged file is not reported
# (tests/fuzz/hdf5_leaks.supp).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-asan"
seconds=${FUZZ_SECONDS:-}
runs_each=${FUZZ_RUNS:-}
chunk_seconds=${FUZZ_CHUNK_SECONDS:-1200}
jobs=${FUZZ_JOBS:-1}   # a campaign's fuzzing processes side by side
read -r -a targets <<<"${FUZZ_TARGETS:-scene config message genome run_file run_history migrant_file}"
hdf5_targets=" run_file run_history migrant_file "
# HDF5's own leaks on damaged files are not findings (tests/fuzz/hdf5_leaks.supp)
declare -A lsan_options
for t in $hdf5_targets; do lsan_options[$t]="suppressions=$root/tests/fuzz/hdf5_leaks.supp:print_suppressions=0"; done

# hdf5s_own, sort_reports: which findings are the HDF5 library's own
source "$root/launch/fuzz_reports.sh"

# fuzz T ARGS...: runs target T's fuzzer with ARGS and the limits of its kind
# (-timeout: one input may take that long [s]; -rss_limit_mb: the process that
# much memory; -malloc_limit_mb: one allocation that much). An HDF5 seed takes
# under 0.2 s, start-up included, and each hang in a damaged global heap costs
# the target its whole timeout: 1 s. HDF5 allocates huge buffers for a damaged
# size field before it checks the checksum: 256 MB (springbok's readers
# allocate no more than a file's own size, which a seed keeps under a megabyte).
# With report_path set, the sanitizers write their reports to report_path.<pid>.
fuzz() {
  local t=$1 timeout=10 malloc_limit=2048 work="$build/fuzz-run/$1"
  shift
  [[ $hdf5_targets == *" $t "* ]] && timeout=1 && malloc_limit=256
  timeout=${timeout_each:-$timeout}
  local sanitizer_log=${report_path:+log_path=$report_path}
  (cd "$work" && TMPDIR="$scratch/$t" LSAN_OPTIONS="${lsan_options[$t]:-}" ASAN_OPTIONS="$sanitizer_log" UBSAN_OPTIONS="$sanitizer_log" \
     "$build/tests/fuzz/${t}_fuzzer" "$@" \
     -timeout="$timeout" -rss_limit_mb=2048 -malloc_limit_mb="$malloc_limit" -artifact_prefix="$work/findings/")
}

# set_aside T FINDING REPORT: true, and the finding moved to T's hdf5/ with
# its report, when T reads HDF5 files and the report is HDF5's own finding
set_aside() {
  local work="$build/fuzz-run/$1"
  [[ $hdf5_targets == *" $1 "* ]] && hdf5s_own "$3" || return 1
  cp "$3" "$work/hdf5/$(basename "$2").log"
  mv "$2" "$work/hdf5/"
}

# Runs each input of target $1's committed corpus once, in one process, in
# the order of their names. No input of it hangs: the timeout is there to
# name one that starts to, and is long enough (60 s, against well under a
# second each) that a loaded machine never trips it.
replay() {
  local t=$1 work="$build/fuzz-run/$1" start=$SECONDS status=0 inputs
  inputs=("$root/tests/fuzz/corpus/$t"/*)
  timeout_each=60 fuzz "$t" "${inputs[@]}" >"$work/log" 2>&1 || status=$?
  if [ "$status" -ne 0 ] || [ "$(grep -c '^Executed ' "$work/log")" -ne ${#inputs[@]} ]; then
    printf '%-13s FAILED on its committed corpus (exit status %s, log: %s)\n' "$t" "$status" "$work/log"
    grep -m 3 -E 'ERROR|invariant broken|runtime error|uncaught|^Running' "$work/log" | sed 's/^/    /' || true
    return 1
  fi
  printf '%-13s %9s inputs replayed in %4d s, no crash in springbok\n' "$t" "${#inputs[@]}" "$((SECONDS - start))"
}

# Runs target $1 for FUZZ_SECONDS, restarting libFuzzer past each finding of
# HDF5's own; prints its line; returns 1 on a finding of springbok's.
bounded_run() {
  local t=$1 work="$build/fuzz-run/$1" ran=0 in_hdf5=0 start=$SECONDS limit status n found
  while limit=$((seconds - (SECONDS - start))) && [ "$limit" -gt 0 ]; do
    status=0
    fuzz "$t" -max_total_time="$limit" -print_final_stats=1 "$work/corpus" \
      "$root/tests/fuzz/corpus/$t" >"$work/log" 2>&1 || status=$?
    n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -n 1)
    ran=$((ran + ${n:-0}))
    found=$(find "$work/findings" -type f | head -n 1)
    [ "$status" -eq 0 ] && [ -z "$found" ] && break
    if [ -n "$found" ] && set_aside "$t" "$found" "$work/log"; then
      in_hdf5=$((in_hdf5 + 1))
      continue
    fi
    printf '%-13s FAILED after %s inputs: %s (log: %s)\n' "$t" "$ran" "${found:-exit status $status}" "$work/log"
    grep -m 3 -E 'ERROR|invariant broken|runtime error|uncaught' "$work/log" | sed 's/^/    /' || true
    return 1
  done
  report_target "$t" "$ran" "$start" "$in_hdf5"
}

# Runs target $1 for FUZZ_RUNS inputs in libFuzzer's fork mode, which goes on
# past a crash, a hang or an out-of-memory (a restart over the whole corpus
# after each of HDF5's would take most of an HDF5 target's time), in chunks of
# FUZZ_CHUNK_SECONDS over the corpus grown so far: a fork-mode job is given
# longer as the campaign goes on, up to 300 s, and its rate falls as it runs.
# A job's log goes with the job, so each sanitizer report is kept apart
# (log_path, reports/job.<pid>) and sorted by classify_reports. Then each input
# the campaign kept is run alone for its report (a hang's only when some hang
# stopped outside HDF5): HDF5's own are set aside, one
# that passes alone is listed apart (its report is among the jobs'), any
# other fails.
campaign() {
  local t=$1 work="$build/fuzz-run/$1" start=$SECONDS ran=0 chunk=0 n finding alone in_hdf5=0 failed=() unreproduced=0
  while [ "$ran" -lt "$runs_each" ]; do
    chunk=$((chunk + 1))
    report_path="$work/reports/job" fuzz "$t" -fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
      -runs=$((runs_each - ran)) -max_total_time="$chunk_seconds" "$work/corpus" "$root/tests/fuzz/corpus/$t" \
      >"$work/log.$chunk" 2>&1 || true   # fork mode exits with its last job's status
    n=$(sed -n -E 's/^#([0-9]+): cov:.*/\1/p' "$work/log.$chunk" | tail -n 1)
    if [ "${n:-0}" -eq 0 ]; then   # no input run: another chunk would do no better
      printf '%-13s FAILED: the fuzzer did not run (log: %s)\n' "$t" "$work/log.$chunk"
      return 1
    fi
    ran=$((ran + n))
  done
  classify_reports "$t" || failed+=("$work/reports")
  for finding in "$work"/findings/*; do
    [ -e "$finding" ] || continue
    if [[ $(basename "$finding") == timeout-* ]] && [ "$hangs_elsewhere" -eq 0 ]; then   # every hang's stack was in HDF5
      mv "$finding" "$work/hdf5/"
      in_hdf5=$((in_hdf5 + 1))
      continue
    fi
    alone=0
    fuzz "$t" "$finding" >"$finding.log" 2>&1 || alone=$?
    if [ "$alone" -eq 0 ]; then   # passes alone: kept, listed, and not counted as springbok's
      mv "$finding" "$finding.log" "$work/unreproduced/"
      unreproduced=$((unreproduced + 1))
    elif set_aside "$t" "$finding" "$finding.log"; then
      rm -f "$finding.log"
      in_hdf5=$((in_hdf5 + 1))
    else
      failed+=("$finding")
    fi
  done
  [ "$unreproduced" -gt 0 ] && printf '%-13s %s findings passed when run alone (a hang on a loaded machine, or a crash that needed the state earlier inputs left in its process, whose report is among the jobs'"'"'): %s\n' \
    "$t" "$unreproduced" "$work/unreproduced"
  if [ ${#failed[@]} -gt 0 ]; then
    printf '%-13s FAILED after %s inputs: %s\n' "$t" "$ran" "${failed[*]}"
    for finding in "${failed[@]}"; do
      [ -f "$finding.log" ] && grep -m 3 -E 'ERROR|invariant broken|runtime error|uncaught' "$finding.log" | sed 's/^/    /'
    done
    return 1
  fi
  report_target "$t" "$ran" "$start" "$in_hdf5"
}

# classify_reports T: sorts the reports of T's campaign (sort_reports)
classify_reports() {
  local reads_hdf5=0
  [[ $hdf5_targets == *" $1 "* ]] && reads_hdf5=1
  sort_reports "$1" "$build/fuzz-run/$1" "$reads_hdf5"
}

report_target() {   # report_target T INPUTS START IN_HDF5
  local note=""
  [ "$4" -gt 0 ] && note=" ($4 in the HDF5 library itself, set aside in $build/fuzz-run/$1/hdf5)"
  printf '%-13s %9s inputs in %4d s, no crash in springbok%s\n' "$1" "$2" "$((SECONDS - $3))" "$note"
}

# The scratch files each input is written to, and libFuzzer's own, in memory
# where there is a tmpfs (15 s of run_file, side by side: 1,629 inputs from
# /dev/shm, 504 from disk).
scratch_root=/dev/shm
[ -d "$scratch_root" ] && [ -w "$scratch_root" ] || scratch_root=$build
scratch=$(mktemp -d "$scratch_root/springbok-fuzz.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

failed=0
# FUZZ_RESORT=1: sorts again, by the rules of launch/fuzz_reports.sh, the
# reports the last campaign of each target left in build-asan/fuzz-run/
# (after a change to the rules), and fails on a finding it could not place.
if [ "${FUZZ_RESORT:-0}" = 1 ]; then
  for t in "${targets[@]}"; do
    work="$build/fuzz-run/$t"
    for report in "$work"/hdf5/job.*; do [ -e "$report" ] && mv "$report" "$work/reports/"; done
    classify_reports "$t" || failed=1
    for finding in "$work"/findings/*; do
      [ -e "$finding" ] && [[ $finding != *.log ]] && printf '    not placed: %s\n' "$finding" && failed=1
    done
  done
  exit "$failed"
fi

# the fuzz targets, and the tests beside them; FUZZ_BUILD=0 runs those built
# (a campaign restarted on a tree whose readers have not changed)
[ "${FUZZ_BUILD:-1}" = 0 ] || bash "$root/launch/asan_build.sh"
source "$root/launch/sanitizer_symbols.sh"

for t in "${targets[@]}"; do
  rm -rf "$build/fuzz-run/$t"
  mkdir -p "$build/fuzz-run/$t/"{corpus,findings,hdf5,unreproduced,reports} "$scratch/$t"
  if [ -n "$runs_each" ]; then campaign "$t" || failed=1
  elif [ -n "$seconds" ]; then bounded_run "$t" || failed=1
  else replay "$t" || failed=1
  fi
done
exit "$failed"
