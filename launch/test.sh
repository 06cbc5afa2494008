#!/usr/bin/env bash
# The whole test suite: install what is missing, build, run ctest; then the
# simulator's bit-identity tests cross-built for 64-bit ARM, under QEMU; the
# multi-threaded core tests under ThreadSanitizer; every fuzz target's
# committed corpus replayed; and the unit, CLI and MPI tests again under
# AddressSanitizer and UndefinedBehaviorSanitizer (docs/RELIABILITY.md).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/launch/install-deps.sh"
bash "$root/viewer/install.sh"   # Chromium, ffmpeg, matplotlib, npm packages for the viewer tests
# the XDMF sidecar's tests read it as meshio and ParaView do; the Slurm tests
# start a one-node cluster of Debian's Slurm (tests/slurm/); the docs' commands
# (doc_commands) use jq and valgrind too, and would skip those without them;
# the Python module's tests (tests/python/) run pytest, and its examples
# (docs/PYTHON.md) read run files with h5py and optimise with scipy
"$root/launch/install-deps.sh" python3-meshio paraview python3-paraview \
  slurmctld slurmd slurm-client munge jq valgrind python3-pytest python3-h5py python3-scipy
"$root/launch/build.sh"
status=0
# The Slurm tests (tests/slurm/) spend most of their time waiting in Slurm's
# queue, a requeued job for its credential to expire: they run beside the
# others, six at a time, and their output follows once both are done
slurm_log=$root/build/slurm-tests.log
ctest --test-dir "$root/build" --output-on-failure -L slurm -j6 >"$slurm_log" 2>&1 &
slurm_tests=$!
ctest --test-dir "$root/build" --output-on-failure -j"$(nproc)" -LE slurm || status=$?
wait "$slurm_tests" || status=$?
echo "== the Slurm tests on a one-node cluster, run beside the others (ctest -L slurm)"
cat "$slurm_log"
echo "== the same bits on aarch64 (launch/test_aarch64.sh)"
bash "$root/launch/test_aarch64.sh" || status=$?
echo "== the multi-threaded core under ThreadSanitizer (launch/test_threads.sh)"
bash "$root/launch/test_threads.sh" || status=$?
echo "== every reader's fuzz corpus replayed (launch/test_fuzz.sh)"
bash "$root/launch/test_fuzz.sh" || status=$?
echo "== the tests under ASan + UBSan (launch/test_sanitizers.sh)"
bash "$root/launch/test_sanitizers.sh" || status=$?
exit "$status"
