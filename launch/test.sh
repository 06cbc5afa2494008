#!/usr/bin/env bash
# The whole test suite: install what is missing, build, run ctest.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/launch/install-deps.sh"
bash "$root/viewer/install.sh"   # Chromium, ffmpeg, matplotlib, npm packages for the viewer tests
"$root/launch/build.sh"
exec ctest --test-dir "$root/build" --output-on-failure -j"$(nproc)"
