#!/usr/bin/env bash
# Installs every Debian 12 package that liosam's build, tests and demo need. Idempotent.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libceres-dev libtbb-dev libyaml-cpp-dev libgeographiclib-dev
  libnanoflann-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libstd-msgs-dev
  libroscpp-dev libtf2-ros-dev libtf2-geometry-msgs-dev libvisualization-msgs-dev libstd-srvs-dev
  python3-rosmaster python3-rosbag python3-rosparam python3-roslaunch rosout
  python3-nav-msgs python3-sensor-msgs python3-tf2-msgs python3-std-srvs python3-yaml
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "install_deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
