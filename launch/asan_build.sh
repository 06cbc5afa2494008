#!/usr/bin/env bash
# Builds what the AddressSanitizer + UndefinedBehaviorSanitizer stages run into
# build-asan/: everything ctest runs (launch/test_sanitizers.sh) and the
# libFuzzer targets (launch/test_fuzz.sh), from one build of the libraries.
# clang 14, since libFuzzer is clang's; SPRINGBOK_FUZZ instruments every
# library for both sanitizers and for the fuzzers' coverage.
#
# -O1 -g1: a few times faster than -O0 under ASan with every access still
# checked, and line tables, all a report's stack needs; NDEBUG is not set, so
# the debug checks stay on. Only the SIMD targets this CPU runs are compiled
# (SPRINGBOK_SIMD_THIS_CPU_ONLY): core/lane_kernel.cpp holds every target's
# physics and is the build's long pole, minutes of a core under both
# sanitizers. Ninja, so that the tests compile while it does.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-asan"
log="$build/build.log"

"$root/launch/install-deps.sh"   # the project's own packages
# llvm-14 for llvm-symbolizer and libc6-dbg for libc's own function names: a
# report names its frames by them (launch/sanitizer_symbols.sh)
"$root/launch/install-deps.sh" clang libclang-rt-14-dev libomp-14-dev ninja-build llvm-14 libc6-dbg
mkdir -p "$build"
# a folder configured by another generator cannot be reconfigured by Ninja
if [ -f "$build/CMakeCache.txt" ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$build/CMakeCache.txt"; then
  rm -rf "$build" && mkdir -p "$build"
fi

start=$SECONDS
echo "== building the tests and fuzz targets under ASan + UBSan in $build (log: $log)" >&2
if ! { cmake -S "$root" -B "$build" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
         -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
         -DSPRINGBOK_FUZZ=ON -DSPRINGBOK_SIMD_THIS_CPU_ONLY=ON -DSPRINGBOK_PYTHON=OFF &&
       cmake --build "$build" -j"$(nproc)" --target springbok_tests springbok_fuzzers
     } >"$log" 2>&1; then
  tail -n 60 "$log" >&2
  echo "sanitizer build failed (log: $log)" >&2
  exit 1
fi
echo "built in $((SECONDS - start)) s" >&2
