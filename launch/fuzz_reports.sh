# Sourced by launch/test_fuzz.sh: how a sanitizer report of a fuzz target is
# told to be the HDF5 library's own finding or springbok's
# (tests/fuzz/report_rules_test.sh checks each rule on kept reports).
#
# The HDF5 library is not instrumented and has no frame pointers: a stack
# that enters it ends there, so memory HDF5 allocated is named by a stack of
# HDF5 frames alone, and memory springbok allocated by springbok's frames.

# springboks_frame: a stack frame in springbok's code, the fuzz targets' included
springboks_frame=' in (springbok::|LLVMFuzzerTestOneInput)'

# hdf5_fault REPORT: true when the first frame of the stack in REPORT outside
# the sanitizers (their allocators and the libc string functions they
# intercept, and libc's own variants of those, as __memset_avx512_unaligned_erms),
# libc, libstdc++ and libFuzzer is in libhdf5.
hdf5_fault() {
  local first
  first=$(grep -E '^ +#[0-9]+ ' "$1" |
            grep -v -E '/libc\.so|libstdc\+\+|fuzzer::|__sanitizer|__asan|__interceptor|__ubsan| in (malloc|calloc|realloc|operator new|strn?dup|mem(cpy|move|set|cmp|chr)|str(n?len|n?cmp|n?cpy|n?cat|r?chr|str)) | in __(mem|str)[a-z0-9_]* ' |
            head -n 1)
  [[ $first == *libhdf5* ]]
}

# names_springboks_memory REPORT [freed]: true when the memory REPORT names
# was allocated by springbok (and, with `freed`, has been freed since). One
# process reads the report: under pipefail, `sed | grep -q` can fail when
# grep's early exit stops sed with SIGPIPE.
names_springboks_memory() {
  awk -v ours="$springboks_frame" '/allocated by thread/ { section = 1 } section && /^$/ { section = 0 }
       section && $0 ~ ours { found = 1 } END { exit !found }' "$1" || return 1
  [ "${2:-}" != freed ] || grep -q '^freed by thread' "$1"
}

# hdf5_site REPORT: the libhdf5 frames of REPORT's first stack up to
# springbok's first: where in the library the fault is, as offsets into it,
# the same in every process.
hdf5_site() {
  awk -v ours="$springboks_frame" '/^ +#[0-9]+ / { seen = 1; if ($0 ~ ours) exit; print; next } seen { exit }' "$1" |
    grep -o -E 'libhdf5[^ ()]*\+0x[0-9a-f]+' | tr '\n' ' '
}

# hdf5s_own REPORT: true when the finding REPORT tells of is the HDF5
# library's own: the fault is in libhdf5 on memory that is not springbok's.
hdf5s_own() { hdf5_fault "$1" && ! names_springboks_memory "$1"; }

# sort_reports T WORK READS_HDF5: sorts the sanitizer reports of target T
# in WORK/reports/ (job.*). When T reads HDF5 files (READS_HDF5 = 1), HDF5's
# own go to WORK/hdf5/, hangs (libFuzzer's alarm in the stack) among them;
# so does a fault in HDF5 on a block springbok had freed when the same site
# in HDF5 faulted on memory springbok never held too: a pointer that a
# damaged file sent astray lands on whichever block last held that address,
# and springbok hands HDF5 no freed memory. A hang stopped elsewhere stays,
# counted in hangs_elsewhere, for its input to be run alone; any other report
# is springbok's: named, and the return status 1. Prints the counts.
sort_reports() {
  local t=$1 work=$2 reads_hdf5=$3 report in_hdf5=0 hangs_in_hdf5=0 on_freed=0 springboks=() on_springboks_freed=()
  local -A own_sites=()
  hangs_elsewhere=0
  for report in "$work"/reports/job.*; do
    [ -e "$report" ] || continue
    if [ "$reads_hdf5" = 1 ] && hdf5s_own "$report"; then
      grep -q 'AlarmCallback' "$report" && hangs_in_hdf5=$((hangs_in_hdf5 + 1))
      own_sites["$(hdf5_site "$report")"]=1
      mv "$report" "$work/hdf5/"
      in_hdf5=$((in_hdf5 + 1))
    elif grep -q 'AlarmCallback' "$report"; then
      hangs_elsewhere=$((hangs_elsewhere + 1))
    elif [ "$reads_hdf5" = 1 ] && hdf5_fault "$report" && names_springboks_memory "$report" freed; then
      on_springboks_freed+=("$report")
    else
      springboks+=("$report")
    fi
  done
  for report in "${on_springboks_freed[@]}"; do
    if [ -n "${own_sites[$(hdf5_site "$report")]:-}" ]; then
      mv "$report" "$work/hdf5/"
      in_hdf5=$((in_hdf5 + 1)) on_freed=$((on_freed + 1))
    else
      springboks+=("$report")
    fi
  done
  if [ "$reads_hdf5" = 1 ]; then
    printf '%-13s job reports: %d in HDF5 (%d of them hangs, %d on a block springbok had freed, at a site that faulted on HDF5'"'"'s own memory too; moved to %s), %d hangs stopped elsewhere, %d in springbok\n' \
      "$t" "$in_hdf5" "$hangs_in_hdf5" "$on_freed" "$work/hdf5" "$hangs_elsewhere" "${#springboks[@]}"
  else
    printf '%-13s job reports: %d hangs, %d others\n' "$t" "$hangs_elsewhere" "${#springboks[@]}"
  fi
  for report in "${springboks[@]}"; do
    printf '    %s: %s\n' "$report" "$(grep -m 1 -E 'ERROR|runtime error|#[0-9]+ ' "$report")"
  done
  [ ${#springboks[@]} -eq 0 ]
}
