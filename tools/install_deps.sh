#!/usr/bin/env bash
# Installs every build and test dependency of protean from Debian 12 packages.
# Safe to run twice: apt-get only installs what is missing; the package index is
# refreshed only when something is missing (or PROTEAN_APT_UPDATE=1).
#   bash tools/install_deps.sh                 everything
#   bash tools/install_deps.sh --program-only  without the ROS 1 packages (protean export
#                                              --bag and its test need them; the program
#                                              builds without)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbullet-dev libeigen3-dev libosmesa6-dev
  catch2 libyaml-cpp-dev liburdfdom-dev
  libcli11-dev nlohmann-json3-dev libtinyobjloader-dev libstb-dev libpng-dev libsodium-dev fonts-dejavu-core
  slurm-wlm munge
  clang libclang-rt-14-dev clang-format
  python3 python3-yaml python3-dev python3-numpy python3-pytest python3-matplotlib pybind11-dev
  python3-venv python3-pip python3-setuptools python3-wheel python3-pandas python3-nbclient python3-nbformat python3-ipykernel jupyter-notebook mypy
  ffmpeg
)
# ROS 1 as Debian 12 ships it: rosbag, roscpp and the message packages (C++ for protean
# export --bag and the FTO filter node; Python, the master and roslaunch for the tests;
# RViz under Xvfb for the docs' pictures of a bag).
ros_packages=(
  librosbag-dev libroscpp-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev
  libtf2-msgs-dev libstd-msgs-dev
  python3-rosbag python3-sensor-msgs python3-nav-msgs python3-geometry-msgs python3-visualization-msgs
  python3-tf2-msgs python3-std-msgs python3-rospy python3-rosmaster python3-roslaunch
  rviz xvfb
)
if [ "${1:-}" != --program-only ]; then packages+=("${ros_packages[@]}"); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ] && [ "${PROTEAN_APT_UPDATE:-0}" != 1 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
echo "install_deps: installing ${missing[*]:-(refresh only)}"
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${packages[@]}"
