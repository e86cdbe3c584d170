#!/usr/bin/env bash
# Builds the project against Debian 12's plain VTK 9.1 (libvtk9-dev + python3-vtk9, no ParaView) in a throwaway
# Debian 12 root, and runs the core, filter, Python and CLI tests there. A chroot because python3-vtk9 conflicts
# with python3-paraview, so the two cannot share one system. Needs root, debootstrap and Debian's apt mirror.
#
#   sudo bash Testing/check-plain-vtk.sh [ROOT]     (default ROOT: /var/tmp/lps-plain-vtk; about 2 GB)
#
# The root is kept for a quicker rerun (debootstrap and apt are skipped once done); rm -rf ROOT to drop it.
# LPS_PLAIN_VTK_MIRROR overrides the mirror, LPS_PLAIN_VTK_JOBS the build's -j (default: nproc).
set -euo pipefail

SRC="$(cd "$(dirname "$0")/.." && pwd)"
ROOT="${1:-/var/tmp/lps-plain-vtk}"
MIRROR="${LPS_PLAIN_VTK_MIRROR:-http://deb.debian.org/debian}"
JOBS="${LPS_PLAIN_VTK_JOBS:-$(nproc)}"
# dpkg-dev and file: cpack -G DEB for the install.debian_package test.
PACKAGES="cmake g++ make libvtk9-dev python3-vtk9 libeigen3-dev libspectra-dev libgtest-dev python3-numpy
  xvfb xauth dpkg-dev file"

[ "$(id -u)" -eq 0 ] || { echo "check-plain-vtk: needs root (debootstrap, chroot, mount)" >&2; exit 1; }
command -v debootstrap >/dev/null || { echo "check-plain-vtk: apt-get install debootstrap" >&2; exit 1; }

step() { echo "check-plain-vtk: [$(date -u +%H:%M:%S)] $*"; }
t0=$SECONDS

if [ ! -f "$ROOT/.lps-bootstrapped" ]; then
  step "debootstrap --variant=minbase bookworm $ROOT"
  debootstrap --variant=minbase bookworm "$ROOT" "$MIRROR" > "$ROOT.debootstrap.log" 2>&1 ||
    { tail -20 "$ROOT.debootstrap.log" >&2; exit 1; }
  touch "$ROOT/.lps-bootstrapped"
fi

# Mounts for apt, Xvfb and the tests; always undone, even on failure or Ctrl-C.
mounted=()
cleanup() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount "${mounted[i]}" 2>/dev/null || umount -l "${mounted[i]}" || true
  done
}
trap cleanup EXIT
mount -t proc proc "$ROOT/proc" && mounted+=("$ROOT/proc")
mount -t sysfs sys "$ROOT/sys" && mounted+=("$ROOT/sys")
mount --bind /dev "$ROOT/dev" && mounted+=("$ROOT/dev")
mount --bind /dev/pts "$ROOT/dev/pts" && mounted+=("$ROOT/dev/pts")
cp /etc/resolv.conf "$ROOT/etc/resolv.conf"

in_root() { chroot "$ROOT" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 \
  DEBIAN_FRONTEND=noninteractive bash -c "$1"; }

if [ "$(cat "$ROOT/.lps-packages" 2>/dev/null)" != "$(echo $PACKAGES)" ]; then
  step "apt-get install (plain VTK, no ParaView): $(echo $PACKAGES)"
  in_root "apt-get update -qq && apt-get install -y -qq --no-install-recommends $(echo $PACKAGES)" \
    > "$ROOT.apt.log" 2>&1 || { tail -30 "$ROOT.apt.log" >&2; exit 1; }
  echo $PACKAGES > "$ROOT/.lps-packages"
fi
in_root "dpkg-query -W -f='\${Package} \${Version}\n' libvtk9-dev python3-vtk9 cmake g++ 2>/dev/null | sed 's/^/  /'"
in_root "dpkg-query -W python3-paraview paraview >/dev/null 2>&1" && { echo "ParaView is in the root" >&2; exit 1; }

# The working tree as it is (tracked and untracked files, not the ignored build trees); an earlier run's build
# directory is kept, so a rerun builds incrementally (LPS_PLAIN_VTK_FRESH=1: from scratch).
step "copy $SRC -> $ROOT/src"
[ -n "${LPS_PLAIN_VTK_FRESH:-}" ] && rm -rf "$ROOT/src/build"
[ -d "$ROOT/src/build" ] && mv "$ROOT/src/build" "$ROOT/build.keep"
rm -rf "$ROOT/src" && mkdir -p "$ROOT/src"
[ -d "$ROOT/build.keep" ] && mv "$ROOT/build.keep" "$ROOT/src/build"
(cd "$SRC" && git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf - 2>/dev/null) |
  tar -xf - -C "$ROOT/src"

step "configure (-DLPS_WITH_PARAVIEW=OFF)"
t1=$SECONDS
in_root "cmake -S /src -B /src/build -DCMAKE_BUILD_TYPE=Release -DLPS_WITH_PARAVIEW=OFF" > "$ROOT.configure.log" 2>&1 ||
  { tail -40 "$ROOT.configure.log" >&2; exit 1; }
step "build -j$JOBS"
in_root "cmake --build /src/build -j $JOBS" > "$ROOT.build.log" 2>&1 ||
  { grep -B2 -A8 -m5 'error' "$ROOT.build.log" >&2 || tail -40 "$ROOT.build.log" >&2; exit 1; }
t2=$SECONDS
in_root "ls /src/build/bin /src/build/lib | tr '\n' ' '; echo; /src/build/bin/lps --version"

# The core and filter tests decide; then the rest of the suite (Python package, CLI, images) is reported too.
XVFB='xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"'
step "ctest -R '^(core|filters)\\.'"
set +e
in_root "cd /src/build && $XVFB ctest --output-on-failure -j $JOBS -R '^(core|filters)\\.'" 2>&1 | tee "$ROOT.ctest-core.log" | tail -15
core_rc=${PIPESTATUS[0]}
step "ctest (the other tests)"
in_root "cd /src/build && $XVFB ctest --output-on-failure -j $JOBS -E '^(core|filters)\\.'" > "$ROOT.ctest-rest.log" 2>&1
rest_rc=$?
set -e
grep -E '^ *[0-9]+/[0-9]+ Test|tests passed|tests failed|The following|^\s+[0-9]+ - ' "$ROOT.ctest-rest.log" || tail -20 "$ROOT.ctest-rest.log"
t3=$SECONDS
step "done: configure+build $((t2 - t1)) s, tests $((t3 - t2)) s, all $((t3 - t0)) s;" \
  "core/filter tests rc=$core_rc, other tests rc=$rest_rc (logs: $ROOT.*.log)"
exit "$core_rc"
