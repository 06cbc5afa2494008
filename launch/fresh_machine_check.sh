#!/usr/bin/env bash
# The README's test command as CI runs it, on a machine that has nothing but
# a minimal Debian 12: builds (once) a bare root with debootstrap's minbase
# variant and git, copies it anew for each check, clones this repository's
# HEAD into it, and runs `CI=true bash .ci/run` there as root with /proc,
# /sys and /dev mounted. It shows what the project's own scripts fail to
# install, which a developer's machine, carrying more packages, hides.
#   sudo bash launch/fresh_machine_check.sh [WORK_DIR]
# WORK_DIR (default /srv/springbok-fresh) keeps the pristine root
# (bookworm/), each check's copy (check.N/) and its log (check.N.log). The
# command's exit status is the test command's. Needs root, debootstrap and
# Debian's package archive.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=${1:-/srv/springbok-fresh}
[ "$(id -u)" -eq 0 ] || { echo "run as root: it makes a chroot" >&2; exit 2; }
mkdir -p "$work"

pristine=$work/bookworm
if [ ! -x "$pristine/usr/bin/git" ]; then
  "$root/launch/install-deps.sh" debootstrap
  rm -rf "$pristine"
  debootstrap --variant=minbase --include=git,ca-certificates bookworm "$pristine" http://deb.debian.org/debian
fi

n=1
while [ -e "$work/check.$n" ]; do n=$((n + 1)); done
box=$work/check.$n
log=$work/check.$n.log
cp -a "$pristine" "$box"
# the network as this machine reaches it: its name servers and its hosts file
# (which names the machine, as an installed Debian's does; debootstrap writes
# none), and the certificate authorities it adds to Debian's (a proxy's,
# say), which the package clients inside need as much as the ones outside
cp /etc/resolv.conf /etc/hosts "$box/etc/"
if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
  cp /usr/local/share/ca-certificates/*.crt "$box/usr/local/share/ca-certificates/"
  chroot "$box" update-ca-certificates >/dev/null
fi
network_env=(NODE_EXTRA_CA_CERTS=/etc/ssl/certs/ca-certificates.crt)
for v in http_proxy https_proxy no_proxy HTTP_PROXY HTTPS_PROXY NO_PROXY; do
  [ -n "${!v:-}" ] && network_env+=("$v=${!v}")
done

mounted=()
unmount_all() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2>/dev/null || true; done
}
trap unmount_all EXIT
# the root a mount point of its own, as a machine's is (a mount namespace
# made inside, as tests/slurm/install_case.sh makes one, needs it), private so
# that nothing mounted inside reaches this machine
mount --bind "$box" "$box" && mounted+=("$box")
mount --make-private "$box"
mount -t proc proc "$box/proc" && mounted+=("$box/proc")
mount --rbind /sys "$box/sys" && mounted+=("$box/sys")
mount --rbind /dev "$box/dev" && mounted+=("$box/dev")
mount -t tmpfs -o size=4g tmpfs "$box/dev/shm" && mounted+=("$box/dev/shm")

git clone -q "$root" "$box/root/springbok"
echo "fresh-machine check $n of $(git -C "$root" rev-parse --short HEAD) in $box (log: $log)" >&2
start=$SECONDS
status=0
chroot "$box" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  LANG=C.UTF-8 CI=true "${network_env[@]}" bash -c 'cd /root/springbok && bash .ci/run' </dev/null >"$log" 2>&1 || status=$?
echo "exit status $status after $(( (SECONDS - start) / 60 )) min $(( (SECONDS - start) % 60 )) s (log: $log)" >&2
exit "$status"
