#!/usr/bin/env bash
# Installs the Debian 12 packages the ParaView 5.11 SDK build needs; quiet and quick when nothing is missing.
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

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/lps-setup-apt.log 2>&1 || {
  echo "setup: apt-get install failed; see /tmp/lps-setup-apt.log" >&2; tail -20 /tmp/lps-setup-apt.log >&2; exit 1; }
echo "setup: done"
