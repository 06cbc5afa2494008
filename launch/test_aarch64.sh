#!/usr/bin/env bash
# The simulator's tests on 64-bit ARM, here on x86-64: cross-builds core/ and
# tests/core/ with Debian's aarch64 compiler and the arm64 libraries, then runs
# the bit-identity tests (pinned trajectory hashes, robots side by side in
# lanes, the energy ledger) under user-mode QEMU. The hashes are the ones the
# x86-64 build checks: a pass means ARM steps every robot to the same bits.
# Extra arguments go to ctest, e.g. -R pinned_hash for the hashes alone.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-aarch64"

as_root=()
[ "$(id -u)" -ne 0 ] && as_root=(sudo)
if ! dpkg --print-foreign-architectures | grep -qx arm64; then
  "${as_root[@]}" dpkg --add-architecture arm64
fi
"$root/launch/install-deps.sh" build-essential cmake g++-aarch64-linux-gnu qemu-user \
  libeigen3-dev libc6:arm64 libgomp1:arm64 libhwy-dev:arm64 libgtest-dev:arm64 libtomlplusplus-dev:arm64

log="$build/build.log"
mkdir -p "$build"
if ! { cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSPRINGBOK_CORE_ONLY=ON \
         -DCMAKE_TOOLCHAIN_FILE="$root/launch/aarch64-toolchain.cmake" &&
       cmake --build "$build" -j"$(nproc)" --target pinned_hash_test lane_group_test ledger_test
     } >"$log" 2>&1; then
  cat "$log" >&2
  echo "aarch64 build failed (log: $log)" >&2
  exit 1
fi
# the emulator runs ARM code ~10-30x slower than the host: generous timeouts
exec ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 1800 \
  -L 'pinned_hash_test|lane_group_test|ledger_test' "$@"
