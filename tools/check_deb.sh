#!/usr/bin/env bash
# Builds the Debian package and checks it on a clean Debian 12: a minimal bookworm made by
# debootstrap from Debian's archive (as root; network to deb.debian.org), the package
# installed there with apt-get (which brings its dependencies), then protean --version,
# a lap of paper_empty with its image, Table 1 on the kinematic engine and the Python
# module; with protean-ros (built when the build has ROS) installed after it, the lap
# exported as a bag. Prints how long each step took. Not part of the test suite: it needs the
# network and root, and about two minutes.
#   bash tools/check_deb.sh [BUILD_DIR]        (default build/; the chroot is removed after)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
[ "$(id -u)" -eq 0 ] || { echo "check_deb: run as root (debootstrap, chroot)"; exit 2; }
command -v debootstrap >/dev/null || apt-get install -y -qq --no-install-recommends debootstrap
top=$(mktemp -d /tmp/protean-deb-check.XXXXXX)
root="$top/chroot"
cleanup() { umount "$root/proc" 2>/dev/null || true; rm -rf "$top"; }
trap cleanup EXIT
step() { local start=$SECONDS; "$@"; echo "check_deb: $(( SECONDS - start )) s: $*" >&2; }

step bash -c "cd '$build' && cpack -G DEB >/dev/null"
deb=$(ls -t "$build"/protean_*_amd64.deb | head -1)
ros_deb=$(ls -t "$build"/protean-ros_*_amd64.deb 2>/dev/null | head -1 || true)
dpkg-deb -f "$deb" Package Version Depends
[ -z "$ros_deb" ] || dpkg-deb -f "$ros_deb" Package Version Depends
step debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian >"$top/debootstrap.log"
cp "$deb" "$root/tmp/" && cp /etc/resolv.conf "$root/etc/resolv.conf"
mount -t proc proc "$root/proc"
name=$(basename "$deb")
step chroot "$root" bash -c "apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq /tmp/$name >/tmp/apt.log"
chroot "$root" bash -ec '
cd /tmp
protean --version
protean run paper_empty --laps 1 --out /tmp/run
grep -q "\"laps_completed\": 1" /tmp/run/summary.json
test -s /tmp/run/trajectory.png
protean table1 --engine kinematic --cases 1 --laps 2 --out /tmp/table1 | tail -3
python3 -c "import protean; r = protean.run(\"paper_empty\", set={\"mission.laps\": 1, \"physics.engine\": \"kinematic\"}); print(\"python:\", r.status)"
'
# protean alone must not have brought ROS.
if chroot "$root" dpkg -l | grep -q librosbag; then echo "check_deb: FAIL: protean brought ROS libraries"; exit 1; fi
if [ -n "$ros_deb" ]; then
  cp "$ros_deb" "$root/tmp/"
  ros_name=$(basename "$ros_deb")
  step chroot "$root" bash -c "DEBIAN_FRONTEND=noninteractive apt-get install -y -qq /tmp/$ros_name >/tmp/apt-ros.log"
  chroot "$root" bash -ec '
  cd /tmp
  protean export /tmp/run --bag /tmp/run.bag
  test -s /tmp/run.bag
  test -x /usr/lib/protean/ros/protean/protean_fto_filter
  '
  echo "check_deb: $ros_name installs beside it and exports the lap as a bag"
fi
echo "check_deb: $name installs and runs on a clean Debian 12"
