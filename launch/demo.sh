#!/usr/bin/env bash
# The main job on its built-in default: install what is missing, build, and
# simulate the walking cube. Arguments go to `springbok simulate`.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/launch/install-deps.sh"
"$root/launch/build.sh"
exec "$root/build/springbok" simulate "$@"
