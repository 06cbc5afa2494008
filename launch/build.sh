#!/usr/bin/env bash
# Configures and builds springbok (Release) into build/. Extra arguments go to
# cmake's configure step, e.g. -DSPRINGBOK_NATIVE=ON; SPRINGBOK_TARGETS names
# what to build (default: everything, the tests included), e.g.
# SPRINGBOK_TARGETS=springbok for the command alone. Shows how far the build
# is (on a terminal one line that updates, else a line every 10%); the
# compiler's output goes to build/build.log, shown when the build fails.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
log="$root/build/build.log"
mkdir -p "$root/build"

failed() {
  cat "$log" >&2
  echo "build failed (log: $log)" >&2
  exit 1
}

# "[45/225] Building CXX object core/CMakeFiles/springbok_core.dir/lane_kernel.cpp.o"
# -> "building  20%  core/lane_kernel.cpp"
show_progress() {
  local shown=-10 line percent file
  while IFS= read -r line; do
    printf '%s\n' "$line" >>"$log"
    [[ $line =~ ^\[([0-9]+)/([0-9]+)\]\ Building\ [A-Z]+\ object\ (.*)\.o$ ]] || continue
    percent=$((100 * BASH_REMATCH[1] / BASH_REMATCH[2]))
    file=$(sed -E 's#CMakeFiles/[^/]+\.dir/##' <<<"${BASH_REMATCH[3]}")
    if [ -t 2 ]; then
      printf '\r\033[Kbuilding %3d%%  %s' "$percent" "$file" >&2
    elif [ "$percent" -ge $((shown + 10)) ]; then
      printf 'building %3d%%  %s\n' "$percent" "$file" >&2
      shown=$percent
    fi
  done
  [ -t 2 ] && printf '\r\033[K' >&2
  return 0
}

start=$SECONDS
echo "configuring springbok in $root/build (log: $log)" >&2
# Ninja: a library's users compile while it does (core/lane_kernel.cpp, every
# SIMD target's physics, is the long pole). A folder configured by another
# generator cannot be reconfigured by it: it is built anew.
if [ -f "$root/build/CMakeCache.txt" ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$root/build/CMakeCache.txt"; then
  echo "build/ was configured for another generator: building it anew" >&2
  find "$root/build" -mindepth 1 -delete
fi
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >"$log" 2>&1 || failed
set +e
targets=()
for t in ${SPRINGBOK_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$root/build" -j"$(nproc)" "${targets[@]}" 2>&1 | show_progress
status=${PIPESTATUS[0]}
set -e
[ "$status" -eq 0 ] || failed
echo "built ${SPRINGBOK_TARGETS:-springbok and its tests} in $((SECONDS - start)) s" >&2
