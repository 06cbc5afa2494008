#!/usr/bin/env bash
# Installs the Debian packages springbok builds with (or the packages named as
# arguments); a quick no-op when they are all present. Runs apt-get as root,
# through sudo when not root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libopenmpi-dev openmpi-bin libeigen3-dev libcereal-dev libspdlog-dev libhdf5-dev
  libgtest-dev libtomlplusplus-dev libcli11-dev libbenchmark-dev nlohmann-json3-dev libhwy-dev
  python3-dev pybind11-dev python3-numpy   # the Python module, python/
)
[ $# -gt 0 ] && packages=("$@")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "installing: ${missing[*]}" >&2
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
