#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz/ with clang (AddressSanitizer and
# UndefinedBehaviorSanitizer over all of springbok's code) into build-asan/
# (launch/asan_build.sh), then runs each over its seed corpus: FUZZ_SECONDS each (8 by default, about
# a minute in all), or FUZZ_RUNS inputs each when that is set (a longer
# campaign); FUZZ_TARGETS picks some of them. Prints one line per target with
# the inputs it ran, and fails when a target finds a crash, a leak, undefined
# behaviour, a timeout or a broken invariant, naming the input that did it
# (kept in build-asan/fuzz-run/<target>/findings/). The inputs a run adds go to
# build-asan/fuzz-run/<target>/corpus/, never to the committed seeds.
#
# The HDF5 library is not instrumented, and mutated files crash or hang it
# inside its own code (its global heap, its metadata cache): such a finding of
# the HDF5 targets is set aside in fuzz-run/<target>/hdf5/ and counted, and the
# target goes on; only findings in springbok's code fail the run. The memory
# HDF5 loses on a damaged file is not reported (tests/fuzz/hdf5_leaks.supp).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-asan"
seconds=${FUZZ_SECONDS:-8}
runs_each=${FUZZ_RUNS:-}
read -r -a targets <<<"${FUZZ_TARGETS:-scene config message genome run_file run_history migrant_file}"
hdf5_targets=" run_file run_history migrant_file "
# HDF5's own leaks on damaged files are not findings (tests/fuzz/hdf5_leaks.supp)
declare -A lsan_options
for t in $hdf5_targets; do lsan_options[$t]="suppressions=$root/tests/fuzz/hdf5_leaks.supp:print_suppressions=0"; done

bash "$root/launch/asan_build.sh"   # the fuzz targets, and the tests beside them

# True when the finding reported in `report` is the HDF5 library's own: the
# first frame of its stack outside the sanitizers (their allocators and the
# libc string functions they intercept, and libc's own variants of those, as
# __memset_avx512_unaligned_erms), libc, libstdc++ and libFuzzer is in
# libhdf5, and no memory it names was allocated by springbok.
hdf5s_own() {
  local report=$1 first
  first=$(grep -E '^ +#[0-9]+ ' "$report" |
            grep -v -E '/libc\.so|libstdc\+\+|fuzzer::|__sanitizer|__asan|__interceptor|__ubsan| in (malloc|calloc|realloc|operator new|strn?dup|mem(cpy|move|set|cmp|chr)|str(n?len|n?cmp|n?cpy|n?cat|r?chr|str)) | in __(mem|str)[a-z0-9_]* ' |
            head -n 1)
  [[ $first == *libhdf5* ]] || return 1
  ! sed -n '/allocated by thread/,/^$/p' "$report" | grep -q springbok
}

# Runs target $1 for its share of time or inputs; prints its line; returns 1
# on a finding of springbok's.
run_target() {
  local t=$1 work="$build/fuzz-run/$1" ran=0 in_hdf5=0 start=$SECONDS limit status n found timeout=10
  # an HDF5 input takes milliseconds; its hangs cost less of the target's time,
  # and so do the huge buffers HDF5 allocates for a damaged size field before
  # it checks the checksum (springbok's readers allocate no more than a
  # file's own size, which a seed keeps under a megabyte)
  local malloc_limit=2048
  [[ $hdf5_targets == *" $t "* ]] && timeout=3 && malloc_limit=256
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/findings" "$work/hdf5" "$work/tmp"
  while :; do
    if [ -n "$runs_each" ]; then
      limit=$((runs_each - ran)) && [ "$limit" -gt 0 ] || break
      limit="-runs=$limit"
    else
      limit=$((seconds - (SECONDS - start))) && [ "$limit" -gt 0 ] || break
      limit="-max_total_time=$limit"
    fi
    status=0
    # -timeout: one input may take that long [s]; -rss_limit_mb: and that much memory
    (cd "$work" && TMPDIR="$work/tmp" LSAN_OPTIONS="${lsan_options[$t]:-}" "$build/tests/fuzz/${t}_fuzzer" "$limit" -timeout="$timeout" -rss_limit_mb=2048 -malloc_limit_mb="$malloc_limit" \
       -print_final_stats=1 -artifact_prefix="$work/findings/" "$work/corpus" "$root/tests/fuzz/corpus/$t") \
      >"$work/log" 2>&1 || status=$?
    n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -n 1)
    ran=$((ran + ${n:-0}))
    found=$(find "$work/findings" -type f | head -n 1)
    [ "$status" -eq 0 ] && [ -z "$found" ] && break
    if [[ $hdf5_targets == *" $t "* ]] && [ -n "$found" ] && hdf5s_own "$work/log"; then
      cp "$work/log" "$work/hdf5/$(basename "$found").log"
      mv "$found" "$work/hdf5/"
      in_hdf5=$((in_hdf5 + 1))
      continue
    fi
    printf '%-13s FAILED after %s inputs: %s (log: %s)\n' "$t" "$ran" "${found:-exit status $status}" "$work/log"
    grep -m 3 -E 'ERROR|invariant broken|runtime error|uncaught' "$work/log" | sed 's/^/    /' || true
    return 1
  done
  local note=""
  [ "$in_hdf5" -gt 0 ] && note=" ($in_hdf5 in the HDF5 library itself, set aside in $work/hdf5)"
  printf '%-13s %9s inputs in %4d s, no crash in springbok%s\n' "$t" "$ran" "$((SECONDS - start))" "$note"
}

failed=0
for t in "${targets[@]}"; do
  run_target "$t" || failed=1
done
exit "$failed"
