#!/usr/bin/env bash
# Write the ROS underlay script of a venv that holds ROS 2 Jazzy from PyPI wheels: what a ROS
# user sources instead of /opt/ros/jazzy/setup.bash before building this repository with
# colcon (`source build/ros_underlay.sh && colcon build`) or running its nodes from a shell.
#
# The wheels install into the venv's prefix as a ROS installation would into /opt/ros/jazzy:
# the ament index and package shares in VENV/share, libraries in VENV/lib (plus the
# site-packages/ros_*.libs directories of the wheels' vendored libraries), Python modules in
# VENV/lib/python3.11/site-packages and executables in VENV/bin. The underlay puts those on
# AMENT_PREFIX_PATH, CMAKE_PREFIX_PATH, PYTHONPATH, LD_LIBRARY_PATH and PATH (prepended, each
# once) and unsets _ROS_WHEELS_BOOTSTRAP_COMPLETE (a guard inherited from another Python would
# stop the wheels' start-up hook from setting up the libraries).
#
# Usage: scripts/write_ros_underlay.sh VENV OUT   (called by scripts/bootstrap.sh; exit 1 with
# one line if VENV has no ROS wheels)
set -euo pipefail

if [[ $# -ne 2 ]]; then
    echo "usage: $0 VENV OUT" >&2
    exit 2
fi
venv="$(cd "$1" 2>/dev/null && pwd)" || { echo "write_ros_underlay: no such venv: $1" >&2; exit 1; }
out="$2"
site="$(echo "$venv"/lib/python3.*/site-packages)"
if [[ ! -d "$venv/share/ament_index/resource_index/packages" || ! -d "$site/rclpy" ]]; then
    echo "write_ros_underlay: $venv holds no ROS 2 wheels (no share/ament_index or rclpy)" >&2
    exit 1
fi
libs="$venv/lib"
for d in "$site"/ros_*.libs; do
    [[ -d "$d" ]] && libs="$libs:$d"
done

# line VAR DIR: a sh line that puts DIR in front of VAR unless VAR already holds it
line() {
    printf 'case ":${%s:-}:" in *":%s:"*) ;; *) export %s="%s${%s:+:$%s}" ;; esac\n' \
        "$1" "$2" "$1" "$2" "$1" "$1"
}
mkdir -p "$(dirname "$out")"
tmp="$out.tmp.$$"
{
    echo "# ROS 2 Jazzy underlay of $venv (PyPI wheels), written by scripts/write_ros_underlay.sh."
    echo "# Source it (bash or sh) before colcon build, or to run the nodes from another shell."
    line AMENT_PREFIX_PATH "$venv"
    line CMAKE_PREFIX_PATH "$venv"
    line PYTHONPATH "$site"
    IFS=: read -r -a dirs <<<"$libs"
    for ((i = ${#dirs[@]} - 1; i >= 0; i--)); do   # the last first: VENV/lib ends up in front
        line LD_LIBRARY_PATH "${dirs[i]}"
    done
    line PATH "$venv/bin"
    echo "unset _ROS_WHEELS_BOOTSTRAP_COMPLETE"
    echo "export ROS_DISTRO=jazzy ROS_VERSION=2 ROS_PYTHON_VERSION=3"
} >"$tmp"
mv "$tmp" "$out"
