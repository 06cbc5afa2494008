#!/usr/bin/env bash
# The unit, CLI and MPI tests under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer: builds what ctest runs into build-asan/ (clang,
# -O1, assertions on: launch/asan_build.sh) and runs it. Any finding fails,
# also one in a process whose exit status a test does not look at (a run
# killed on purpose, a rank mpirun ends): every report goes to
# build-asan/sanitizer-reports/ and the script fails when one is there.
# Extra arguments go to ctest, e.g. -R Scene for some tests only.
#
# Not run here, and why:
#   docs    (doc_commands) runs the docs' commands, which build and test in
#           build/ themselves; its cost is minutes of Chromium and evolutions,
#           and the code it reaches is the CLI the cli tests run
#   viewer  Node and headless Chromium driving `springbok view|render|plot`:
#           the browser's time, not springbok's; the CLI tests cover those
#           commands' C++ side
#   xdmf    Python readers (meshio, ParaView) of a file `springbok simulate`
#           writes, which the CLI and trajectory writer tests also write
#   bench   step_allocations counts heap allocations itself, which the
#           sanitizers' allocator changes; benchmarks are timings
#   slurm   the launch scripts under a real Slurm: their time is Slurm's
#           queue, and the evolve they start is the one the MPI tests run
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-asan"
reports="$build/sanitizer-reports"

bash "$root/launch/asan_build.sh"   # the tests, and the fuzz targets beside them
source "$root/launch/sanitizer_symbols.sh"

rm -rf "$reports" && mkdir -p "$reports"
suppressions="$root/tests/sanitizers"
keep_loaded="$build/keep_modules_loaded.so"
clang -shared -fPIC -O1 -o "$keep_loaded" "$suppressions/keep_modules_loaded.c"
# abort_on_error: a finding ends the process with SIGABRT, not an exit code a
# test might expect; the reports are files, so no test's output filter hides one
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:log_path=$reports/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:abort_on_error=1:log_path=$reports/ubsan"
# intercept_tls_get_addr=0: clang 14's runtime takes a thread-local block of a
# dlopen()ed library (Open MPI's components) whose address ends in 0x010 for
# a glibc 2.19 header and reads its bounds from the two words before it; on
# glibc 2.36 those are any heap data, and LeakSanitizer's exit scan then
# faults ("Tracer caught signal 11") in a rank that had passed. Where the heap
# falls decides when (docs/RELIABILITY.md has the runs that showed it)
export LSAN_OPTIONS="suppressions=$suppressions/lsan.supp:print_suppressions=0:intercept_tls_get_addr=0"
# every process of the tests, mpirun's ranks included, keeps what it loads
export LD_PRELOAD="$keep_loaded${LD_PRELOAD:+:$LD_PRELOAD}"
# Everything runs several times slower here: the hang cases' runs of 150
# generations last as long as their 600 do in a release build, and
# kill_master_anywhere kills 5 times at random (and 4 times at a checkpoint
# write) where the release build's ctest kills 20 times
export HANG_GENERATIONS=150 MASTER_KILLS=5
# mpirun starts the ranks with this environment; local.sh sets the rest
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

start=$SECONDS
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 -LE '^(docs|viewer|xdmf|bench|slurm)$' "$@" ||
  status=$?
echo "ran in $((SECONDS - start)) s" >&2

found=("$reports"/*)
if [ -e "${found[0]}" ]; then
  echo "== ${#found[@]} sanitizer report(s) in $reports:" >&2
  for f in "${found[@]}"; do
    echo "--- $f" >&2
    head -n 60 "$f" >&2
  done
  status=1
fi
exit "$status"
