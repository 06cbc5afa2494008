#!/usr/bin/env bash
# The simulator's multi-threaded tests under ThreadSanitizer: the step team's
# threads (core/step_team.cpp) and the OpenMP loop over a batch's robots
# (core/batch.cpp). Builds core/ and tests/core/ alone into build-tsan/ with
# clang, LLVM's OpenMP runtime (libomp) and its Archer tool, and runs the
# tests that use more than one thread. A race in springbok's code fails.
# Extra arguments go to ctest, e.g. -R StepTeam.
#
# Why clang and not the GCC of the other builds: GCC's OpenMP runtime
# (libgomp) is not built with TSan, so TSan does not see its barriers and
# reports races that are not there, in race-free loops too (a plain
# `omp parallel for` writing its own elements, read after the loop,
# tests/sanitizers/omp_race_free.cpp: reported in 20 of 20 runs with g++ 12
# -fsanitize=thread; docs/RELIABILITY.md). Archer, which libomp loads,
# tells TSan what OpenMP's barriers, tasks and locks order, so what is left to
# report is the code's own races; libomp itself is left out of the checks
# (ignore_noninstrumented_modules), as Archer asks.
#
# What runs: threads_test (the step team, the thread choice), determinism_test
# (a large model's step on 1, 2 and 3 threads), lane_group_test (a batch's
# robots on OpenMP threads) and ledger_test (the energy ledger on 1-3 threads).
# Not run: the single-threaded core tests, which TSan has nothing to check in,
# and pinned_hash_test, whose threaded case is determinism_test's.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-tsan"
log="$build/build.log"

# libclang-rt-14-dev: clang's sanitizer runtimes (libclang_rt.tsan), which
# the clang package alone does not bring
"$root/launch/install-deps.sh" build-essential cmake clang libclang-rt-14-dev libomp-14-dev \
  libeigen3-dev libhwy-dev libgtest-dev libtomlplusplus-dev
# LLVM's libraries, libomp's and Archer's among them: /usr/lib/llvm-14/lib
archer=$(readlink -f "$(clang++ -print-resource-dir)/../../libarcher.so")
[ -f "$archer" ] || { echo "libarcher.so not found (libomp-14-dev ships it)" >&2; exit 1; }
mkdir -p "$build"

start=$SECONDS
echo "== building core/ and its tests under TSan (clang, libomp, Archer) in $build (log: $log)" >&2
if ! { cmake -S "$root" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
         -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
         -DSPRINGBOK_CORE_ONLY=ON -DSPRINGBOK_SANITIZE=thread &&
       cmake --build "$build" -j"$(nproc)" --target threads_test determinism_test lane_group_test ledger_test
     } >"$log" 2>&1; then
  cat "$log" >&2
  echo "TSan build failed (log: $log)" >&2
  exit 1
fi
echo "built in $((SECONDS - start)) s" >&2

export OMP_TOOL_LIBRARIES="$archer"
export TSAN_OPTIONS="halt_on_error=1:ignore_noninstrumented_modules=1:second_deadlock_stack=1"
# Archer must be on, or libomp's synchronisation is invisible to TSan: a
# parallel loop built as the tests are says whether libomp loaded it
probe="$build/archer_probe"
printf '#include <cstdio>\nint main() {\n  int n = 0;\n#pragma omp parallel for reduction(+ : n)\n  for (int i = 0; i < 8; ++i) n += i;\n  std::printf("%%d\\n", n);\n}\n' >"$probe.cpp"
clang++ -O1 -fopenmp=libomp -fsanitize=thread "$probe.cpp" -o "$probe" -Wl,-rpath,"$(dirname "$archer")"
said=$(ARCHER_OPTIONS=verbose=1 "$probe" 2>&1)
grep -q "Archer detected OpenMP application with TSan" <<<"$said" ||
  { echo "Archer did not load ($archer): libomp's barriers would be invisible to TSan" >&2; exit 1; }

start=$SECONDS
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 \
  -L '^(threads_test|determinism_test|lane_group_test|ledger_test)$' "$@" || status=$?
echo "ran in $((SECONDS - start)) s" >&2
exit "$status"
