#!/usr/bin/env bash
# `cmake --install` into a prefix outside the checkout, then what proves the
# install stands on its own: every file the commands and the Slurm scripts
# use is under the prefix, no installed script or file names the checkout or
# the build tree, and the binary says it is the install (and a moved copy of
# the prefix says it is that copy). slurm_installed then submits its scripts.
# Environment: BUILD_DIR, SOURCE_DIR, INSTALL_PREFIX.
set -euo pipefail
fail() { echo "FAIL (install): $*" >&2; exit 1; }

prefix=$INSTALL_PREFIX
rm -rf "$prefix" "$prefix.moved"
cmake --install "$BUILD_DIR" --prefix "$prefix" >"$BUILD_DIR/tests/slurm/install.log" ||
  { cat "$BUILD_DIR/tests/slurm/install.log" >&2; fail "cmake --install failed"; }

share=$prefix/share/springbok
for f in bin/springbok share/springbok/launch/slurm.sbatch share/springbok/launch/slurm_array.sbatch \
  share/springbok/launch/slurm_run.sh share/springbok/launch/configs/gait.toml share/springbok/viewer/launch.sh \
  share/springbok/viewer/package-lock.json share/springbok/study/plot_study.py \
  share/springbok/run/report_runs.py share/springbok/run/plot_learning_curves.py \
  share/springbok/scenes/walking_cube.toml; do
  [ -f "$prefix/$f" ] || fail "$f was not installed"
done
[ ! -e "$share/viewer/node_modules" ] || fail "the viewer's node_modules were installed"

# nothing installed but the binary names the checkout or the build tree; the
# binary keeps the source tree only as where a build-tree binary looks
named=$(grep -rlF -e "$SOURCE_DIR/" -e "$BUILD_DIR" "$prefix" | grep -vx "$prefix/bin/springbok" || true)
[ -z "$named" ] || fail "installed files name the checkout: $named"
grep -q "configured_exe='$prefix/bin/springbok' configured_launch='$share/launch'" "$share/launch/slurm.sbatch" ||
  fail "slurm.sbatch does not name the install: $(grep '^configured_exe' "$share/launch/slurm.sbatch")"

# as a site's module file sets it up: the prefix's bin on PATH, nothing else
version=$(env -i PATH="$prefix/bin:/usr/bin:/bin" springbok --version)
echo "$version"
grep -qx "installed at $prefix" <<<"$version" || fail "--version does not name the install"
env -i PATH="$prefix/bin:/usr/bin:/bin" springbok simulate --json >/dev/null || fail "the installed springbok does not simulate"
# with the checkout and the build tree out of sight, as if deleted (a mount
# namespace of this test's own lays an empty folder over each): the installed
# command simulates, plots, evolves and reads its run from the prefix alone
# (the build tree first: it may lie inside the checkout)
away=$(mktemp -d)
without_checkout() {
  unshare --mount --propagation private sh -c 'mount -t tmpfs none "$2" && mount -t tmpfs none "$1" &&
    shift 2 && cd "$0" && exec env -i PATH="'"$prefix"'/bin:/usr/bin:/bin" HOME="$0" "$@"' \
    "$away" "$SOURCE_DIR" "$BUILD_DIR" "$@"
}
without_checkout sh -c '[ ! -e "$1/CMakeLists.txt" ] && [ ! -e "$2/CMakeCache.txt" ]' sh "$SOURCE_DIR" "$BUILD_DIR" ||
  fail "the checkout is still in sight in the test's mount namespace"
without_checkout springbok simulate "$share/scenes/walking_cube.toml" --duration 0.5 --out walk.h5 >/dev/null ||
  fail "the installed springbok does not simulate an installed scene without the checkout"
without_checkout springbok plot walk.h5 --out energy.png >/dev/null ||
  fail "the installed springbok does not plot without the checkout"
[ -s "$away/energy.png" ] || fail "plot wrote no image"
without_checkout springbok evolve --config "$share/launch/configs/gait.toml" --generations 1 --out run.h5 >/dev/null ||
  fail "the installed springbok does not evolve an installed config without the checkout"
without_checkout springbok inspect run.h5 | grep -q "generation 1 of 1, complete" ||
  fail "the installed springbok does not read its run without the checkout"
rm -rf "$away"

# a moved prefix finds its own files, not the first one's
cp -a "$prefix" "$prefix.moved"
"$prefix.moved/bin/springbok" --version | grep -qx "installed at $prefix.moved" || fail "a moved install names another prefix"
rm -rf "$prefix.moved"
echo "PASS (install), prefix $prefix"
