#!/usr/bin/env bash
# Runs one of the viewer tools behind `springbok view | render | plot`, after
# checking that what it needs is installed (viewer/install.sh installs it all).
#   launch.sh view|render|plot ARGS...
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tool=${1:?usage: launch.sh view|render|plot ARGS...}
shift

fail() {
  echo "springbok $tool: $*" >&2
  exit 1
}

need_node() {
  command -v node >/dev/null || fail "node is not installed (run $here/install.sh)"
  [ -d "$here/node_modules/three" ] && [ -d "$here/node_modules/h5wasm" ] ||
    fail "the viewer's npm packages are missing: run  npm ci --prefix $here"
  # npm ci records what it installed; a newer lock file means they are stale
  if [ "$here/package-lock.json" -nt "$here/node_modules/.package-lock.json" ]; then
    echo "springbok $tool: warning: viewer/node_modules is older than package-lock.json; run  npm ci --prefix $here" >&2
  fi
}

case $tool in
  view)
    need_node
    exec node "$here/serve.mjs" "$@"
    ;;
  render)
    need_node
    command -v ffmpeg >/dev/null || fail "ffmpeg is not installed (apt-get install ffmpeg)"
    [ -x "${SPRINGBOK_CHROMIUM:-/usr/bin/chromium}" ] || fail "chromium is not installed (apt-get install chromium)"
    exec node "$here/render.mjs" "$@"
    ;;
  plot)
    # Debian's python, whatever python3 comes first on PATH: the packages are Debian's
    /usr/bin/python3 -c "import h5py, matplotlib" 2>/dev/null ||
      fail "needs Debian's python3-matplotlib and python3-h5py (apt-get install python3-matplotlib python3-h5py)"
    exec /usr/bin/python3 "$here/plot_energy.py" "$@"
    ;;
  *)
    fail "unknown tool (view, render or plot)"
    ;;
esac
