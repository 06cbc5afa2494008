#!/usr/bin/env bash
# Configures and builds springbok (Release) into build/. Extra arguments go to
# cmake's configure step, e.g. -DSPRINGBOK_NATIVE=ON.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
log="$root/build/build.log"
mkdir -p "$root/build"
# the compiler's chatter goes to build/build.log; it is shown when the build fails
if ! { cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release "$@" &&
       cmake --build "$root/build" -j"$(nproc)"; } >"$log" 2>&1; then
  cat "$log" >&2
  echo "build failed (log: $log)" >&2
  exit 1
fi
