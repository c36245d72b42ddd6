#!/usr/bin/env bash
# Pictures of a run's bag in RViz, with no display: Xvfb, a rosmaster of its own on a free
# port, RViz 1.14 with tools/ros/config/protean.rviz, the bag played on the simulated
# clock, the screen grabbed with ffmpeg.
#   rviz_screenshots.sh RUN_DIR BAG OUT_DIR
# writes OUT_DIR/rviz_lap.png (the whole lap from above, after the bag has played) and
# OUT_DIR/rviz_fto.png (close by the robot as the run's first FTO appears: the FTO in
# orange, the avoider's scan in purple on it). Needs rviz, xvfb and ffmpeg (Debian 12;
# tools/install_deps.sh installs them). tools/reproduce_docs.sh runs it for docs/ros.md.
set -euo pipefail
run_dir=$(realpath "$1") bag=$(realpath "$2") out=$(realpath "$3")
here=$(cd "$(dirname "$0")" && pwd)
for tool in Xvfb rviz rosmaster rosbag ffmpeg; do
  command -v "$tool" >/dev/null || { echo "rviz_screenshots.sh: $tool is missing (tools/install_deps.sh installs it)" >&2; exit 2; }
done
work=$(mktemp -d /tmp/protean-rviz.XXXXXX)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

# A free display and a free port.
display=90
while [ -e "/tmp/.X$display-lock" ] || [ -e "/tmp/.X11-unix/X$display" ]; do display=$((display + 1)); done
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export DISPLAY=:$display ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOME=$work ROS_LOG_DIR=$work ROS_IP=127.0.0.1
export LIBGL_ALWAYS_SOFTWARE=1
width=1200 height=900
Xvfb "$DISPLAY" -screen 0 ${width}x${height}x24 -nolisten tcp -nocursor >"$work/xvfb.log" 2>&1 &
pids+=($!)
rosmaster --core -p "$port" >"$work/master.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do rosparam list >/dev/null 2>&1 && break; sleep 0.1; done
rosparam set use_sim_time true
# The URDF as the bag holds it, for RViz's robot model.
/usr/bin/python3 - "$bag" "$work/robot.urdf" <<'PY'
import sys, rosbag
with rosbag.Bag(sys.argv[1]) as b:
    for _, m, _ in b.read_messages(topics=["/robot_description"]):
        open(sys.argv[2], "w").write(m.data)
PY
rosparam set robot_description -t "$work/robot.urdf"

# shot CONFIG PNG UNTIL_S RATE: RViz on CONFIG, the bag played to UNTIL_S at RATE, a grab.
shot() {
  local config=$1 png=$2 until_s=$3 rate=$4
  rviz -d "$config" >"$work/rviz.log" 2>&1 &
  local rviz_pid=$!
  sleep 6  # RViz draws its first frames in software
  rosbag play --clock -q -r "$rate" -u "$until_s" "$bag" >"$work/play.log" 2>&1
  sleep 3
  ffmpeg -hide_banner -loglevel error -y -f x11grab -draw_mouse 0 -video_size ${width}x${height} -i "$DISPLAY" -frames:v 1 "$png"
  kill "$rviz_pid" 2>/dev/null || true
  wait "$rviz_pid" 2>/dev/null || true
}

# The whole lap, from above.
duration=$(/usr/bin/python3 -c "import rosbag; b = rosbag.Bag('$bag'); print(b.get_end_time() + 1)")
sed 's/^      Keep: 400$/      Keep: 1000/' "$here/config/protean.rviz" >"$work/lap.rviz"
shot "$work/lap.rviz" "$out/rviz_lap.png" "$duration" 10  # slow enough for RViz in software to draw every pose

# Close by, as the first FTO appears: the view follows the robot.
first=$(/usr/bin/python3 -c "import csv; print(float(next(csv.DictReader(open('$run_dir/ftos.csv')))['placed_s']) + 0.3)")
sed -e 's/^      Target Frame: map$/      Target Frame: base_link/' -e 's/^      Scale: 60$/      Scale: 400/' \
  -e 's/^      X: 6$/      X: 0/' -e 's/^      Y: 6$/      Y: 0/' "$here/config/protean.rviz" >"$work/fto.rviz"
shot "$work/fto.rviz" "$out/rviz_fto.png" "$first" 10
for png in "$out/rviz_lap.png" "$out/rviz_fto.png"; do
  [ -s "$png" ] || { echo "rviz_screenshots.sh: no $png (logs in $work)" >&2; trap - EXIT; exit 1; }
done
