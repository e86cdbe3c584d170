#!/usr/bin/env bash
# Installs the Debian 12 packages the ParaView 5.11 SDK build needs and keeps the few whose version changes
# behaviour at Debian's current one; quiet and quick when nothing is missing.
set -euo pipefail

PACKAGES=(
  cmake g++ make xauth xvfb paraview-dev python3-paraview libeigen3-dev
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev libqt5opengl5-dev qtxmlpatterns5-dev-tools
  libutfcpp-dev libdouble-conversion-dev libnetcdf-dev libhdf5-mpi-dev mpi-default-dev libtbb-dev libglew-dev
  libgl2ps-dev libfreetype-dev libexpat1-dev libxml2-dev liblz4-dev liblzma-dev libjpeg-dev libpng-dev libtiff-dev
  libtheora-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libboost-dev python3-dev python3-mpi4py
  libcgns-dev libjsoncpp-dev libprotobuf-dev libgl-dev libx11-dev libxt-dev zlib1g-dev libgdal-dev
  libgtest-dev python3-numpy python3-scipy libspectra-dev
  dpkg-dev file # cpack -G DEB and dpkg-shlibdeps (the install.debian_package test)
  openmpi-bin # mpiexec for the distributed tests (mpi.*) and `mpiexec lps batch`
  clang-format-14 # make format-check (CI) and make format
)

# Libraries whose version changes what the project does, kept at Debian's current version so that the build and the
# tests see what a new user gets: libexpat1's security update 2.5.0-1+deb12u2 made VTK 9.2's XML reader reject
# appended .vtp data (vtkExpatSafeXMLPolyDataReader).
CURRENT=(libexpat1 libexpat1-dev)

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# The package lists are refreshed when older than a day (or absent), so "current" means Debian's of today.
lists_fresh() {
  [ -n "$(find /var/lib/apt/lists -maxdepth 1 -name '*_Packages*' -mmin -1440 2>/dev/null | head -1)" ]
}
updated=0
refresh_lists() {
  [ "$updated" -eq 1 ] && return 0
  $SUDO apt-get update -qq >/tmp/lps-setup-apt-update.log 2>&1 || {
    echo "setup: apt-get update failed; see /tmp/lps-setup-apt-update.log" >&2; tail -5 /tmp/lps-setup-apt-update.log >&2; exit 1; }
  updated=1
}
[ ${#missing[@]} -gt 0 ] && refresh_lists
lists_fresh || refresh_lists

outdated=()
for p in "${CURRENT[@]}"; do
  installed=$(dpkg-query -W -f='${Version}' "$p" 2>/dev/null || true)
  candidate=$(apt-cache policy "$p" 2>/dev/null | awk '/Candidate:/ {print $2}')
  if [ -n "$installed" ] && [ -n "$candidate" ] && [ "$candidate" != "(none)" ] && [ "$installed" != "$candidate" ]; then
    outdated+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && [ ${#outdated[@]} -eq 0 ] && exit 0

[ ${#missing[@]} -gt 0 ] && echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
[ ${#outdated[@]} -gt 0 ] && echo "setup: bringing to Debian's current version: ${outdated[*]}"
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" "${outdated[@]}" >/tmp/lps-setup-apt.log 2>&1 || {
  echo "setup: apt-get install failed; see /tmp/lps-setup-apt.log" >&2; tail -20 /tmp/lps-setup-apt.log >&2; exit 1; }
echo "setup: done"
