#!/usr/bin/env bash
# The main job on its built-in default: install what is missing, build, and
# evolve the default task (launch/configs/default.toml, morphology and
# control) on two MPI ranks of this machine, rank 0 the GA and rank 1 the
# simulations. Writes run.h5 (history and checkpoint; resume with
# `launch/local.sh 2 evolve --resume run.h5 --generations N`) and champion.toml
# (the best robot, to simulate, view or render) in the current folder. Run
# again where run.h5 is, it refuses to replace it: resume it as above, or
# pass --force. Extra arguments go to `springbok evolve`, e.g. --generations 5,
# --seed 2 or --force.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/launch/install-deps.sh"
# the command alone: the tests are the test command's to build
SPRINGBOK_TARGETS=springbok "$root/launch/build.sh"
exec "$root/launch/local.sh" 2 evolve --config "$root/launch/configs/default.toml" \
  --out run.h5 --champion-scene champion.toml "$@"
