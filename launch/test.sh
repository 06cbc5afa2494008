#!/usr/bin/env bash
# The whole test suite: install what is missing, build, run ctest; then the
# simulator's bit-identity tests cross-built for 64-bit ARM, under QEMU.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/launch/install-deps.sh"
bash "$root/viewer/install.sh"   # Chromium, ffmpeg, matplotlib, npm packages for the viewer tests
"$root/launch/install-deps.sh" python3-meshio   # the XDMF sidecar's test reads it as meshio does
"$root/launch/build.sh"
status=0
ctest --test-dir "$root/build" --output-on-failure -j"$(nproc)" || status=$?
echo "== the same bits on aarch64 (launch/test_aarch64.sh)"
bash "$root/launch/test_aarch64.sh" || status=$?
exit "$status"
