#!/usr/bin/env bash
# Installs every Debian 12 package pilsim and its later layers need (idempotent).
# Run as root (or with sudo). Packages already present are skipped quickly.
set -euo pipefail

pkgs=(
  build-essential cmake ninja-build pkg-config ccache git
  libeigen3-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libbullet-dev libassimp-dev liburdfdom-dev liburdfdom-headers-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libboost-program-options-dev
  libopencv-dev
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev libopengl-dev libgles-dev libglx-mesa0
  libglfw3-dev libimgui-dev
  xvfb xauth python3 jq
  clang libclang-rt-14-dev
  slurm-wlm munge parallel
)

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup: all Debian packages present"
fi
