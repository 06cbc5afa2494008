#!/usr/bin/env bash
# The unit, CLI and MPI tests under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer: configures build-asan/ (-O1 -g, assertions on,
# SPRINGBOK_SANITIZE=address,undefined), builds only what ctest runs and runs
# it. Any finding fails, also one in a process whose exit status a test does
# not look at (a run killed on purpose, a rank mpirun ends): every report goes
# to build-asan/sanitizer-reports/ and the script fails when one is there.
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
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-asan"
reports="$build/sanitizer-reports"
log="$build/build.log"

"$root/launch/install-deps.sh"
mkdir -p "$build"

start=$SECONDS
echo "== building the tests under ASan + UBSan in $build (log: $log)" >&2
# -O1: a few times faster than -O0 under ASan, and still every access checked.
# -g1: line tables, all a report's stack needs. The long pole is
# core/lane_kernel.cpp, every SIMD target's physics in one file: minutes of
# one core under ASan + UBSan, while the rest of the build waits for it.
if ! { cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
         -DSPRINGBOK_SANITIZE=address,undefined &&
       cmake --build "$build" -j"$(nproc)" --target springbok_tests
     } >"$log" 2>&1; then
  cat "$log" >&2
  echo "sanitizer build failed (log: $log)" >&2
  exit 1
fi
echo "built in $((SECONDS - start)) s" >&2

rm -rf "$reports" && mkdir -p "$reports"
suppressions="$root/tests/sanitizers"
# abort_on_error: a finding ends the process with SIGABRT, not an exit code a
# test might expect; the reports are files, so no test's output filter hides one
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:log_path=$reports/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:abort_on_error=1:log_path=$reports/ubsan"
export LSAN_OPTIONS="suppressions=$suppressions/lsan.supp:print_suppressions=0"
# mpirun starts the ranks with this environment; local.sh sets the rest
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

start=$SECONDS
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 -LE '^(docs|viewer|xdmf|bench)$' "$@" ||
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
