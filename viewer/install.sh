#!/usr/bin/env bash
# Installs what the viewer, `springbok render | plot` and their tests need:
# Debian's chromium (and a font for it), ffmpeg, python3-matplotlib and
# python3-h5py, node and npm when there is no node at all, then the npm
# packages of package-lock.json when viewer/node_modules is missing or older
# than the lock file. A quick no-op when everything is present. Runs apt-get
# as root, through sudo when not root.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

packages=(chromium fonts-dejavu-core ffmpeg python3-matplotlib python3-h5py)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# node may come from elsewhere than Debian's nodejs package: ask for the commands
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  missing+=(nodejs npm)
fi

if [ ${#missing[@]} -gt 0 ]; then
  echo "viewer: installing ${missing[*]}" >&2
  as_root=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "viewer: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    as_root=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${as_root[@]}" apt-get update -qq
  "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# npm ci leaves node_modules/.package-lock.json behind: its age tells whether
# the tree matches the committed lock file
stamp="$here/node_modules/.package-lock.json"
if [ ! -f "$stamp" ] || [ "$here/package-lock.json" -nt "$stamp" ]; then
  echo "viewer: npm ci" >&2
  npm ci --prefix "$here" --no-audit --no-fund --loglevel=error
fi
