#!/usr/bin/env bash
# ROS 1 from Debian's own packages (Noetic-era: roscore, rospy, the common messages, rosbag),
# for the intervade_ros nodes (ros/) and their test (python/tests/test_ros.py). Idempotent:
# installs only what is missing. Debian's rospy is for the system Python (/usr/bin/python3).
#
#   bash scripts/install-ros.sh
set -euo pipefail
cd "$(dirname "$0")/.."

# shellcheck source=scripts/lib.sh
source scripts/lib.sh

need=()
# ros-core: roscore, roslaunch, rosbag record; python3-*: the Python interfaces of rospy,
# rosbag and the messages (the ros-*-msgs packages hold only their definitions).
for pkg in ros-core python3-rospy python3-rosbag python3-std-msgs python3-geometry-msgs python3-nav-msgs \
    python3-visualization-msgs; do
    dpkg -s "$pkg" >/dev/null 2>&1 || need+=("$pkg")
done
if [ ${#need[@]} -gt 0 ]; then
    apt_install "${need[@]}"
fi
command -v roscore >/dev/null
/usr/bin/python3 -c 'import rospy, rosbag, nav_msgs.msg, geometry_msgs.msg, visualization_msgs.msg, std_msgs.msg'
echo "ROS 1 ready: roscore at $(command -v roscore), rospy for $(/usr/bin/python3 --version)" >&2
