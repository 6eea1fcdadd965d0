#!/usr/bin/env bash
# Installs, idempotently, every Debian 12 package Kinegraph's build and tests need.
# Needs root (or sudo). Safe to run again: apt-get skips what is already there.
# --fuzz also installs what the `fuzz` preset needs (clang 14 with libFuzzer and the
# sanitizer runtimes): tools/fuzz.sh passes it.
set -euo pipefail

PKGS=(
  # toolchain
  g++ binutils cmake ninja-build pkg-config make git ca-certificates
  # Qt 6.4 (Core/Gui/Widgets/Test, private RHI headers, OpenGL, shader baker, serial port)
  qt6-base-dev qt6-base-private-dev libqt6opengl6-dev qt6-shadertools-dev qt6-serialport-dev
  # the probe scopes' plots (QCustomPlot for Qt 6; chosen over Qt Charts, see README)
  libqcustomplot-dev
  # geometry and least squares
  libeigen3-dev
  # USB trackers (Polhemus Liberty/Patriot/G4)
  libusb-1.0-0-dev
  # GL tests without a display; a font for the editor's text on a minimal system
  libgl1-mesa-dri xvfb xauth fonts-dejavu-core
  # the BVH acceptance test: Blender's own importer reads what we write (tst_blender_import)
  blender
  # live output/input over OSC (io.vmc_out, io.vrchat_trackers, source.vmc_in), and the
  # receivers/senders that are not our code in its tests (oscdump, a python3-liblo script)
  liblo-dev liblo-tools python3-liblo
)

if [ "${1:-}" = "--fuzz" ]; then
  PKGS+=(clang libclang-rt-14-dev)
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup-debian.sh: needs root or sudo to install packages" >&2; exit 1; }
  SUDO=sudo
fi

missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-debian.sh: all ${#PKGS[@]} packages present"
  exit 0
fi

echo "setup-debian.sh: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
