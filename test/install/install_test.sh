#!/usr/bin/env bash
# The install space on its own: installs BUILD into a temporary folder,
# adds the rostest checker (a test binary, not installed), and runs the
# water ingress scenario (test/rostest/water_ingress.test, which launches
# the installed mission.launch) in an environment where only that prefix
# is sourced: no devel space, no source folder on ROS_PACKAGE_PATH.
#   test/install/install_test.sh BUILD
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:?usage: install_test.sh BUILD}" && pwd)
staging=$(mktemp -d -t nmr_install.XXXXXX)
ros_home=$(mktemp -d -t nmr_install_ros_home.XXXXXX)
trap 'rm -rf "$staging" "$ros_home"' EXIT

# DESTDIR: catkin installs its setup files to the configured prefix itself
# (an absolute destination), so `--prefix` alone would write them there;
# under DESTDIR everything lands in the staging folder, and the setup
# files find their folder when sourced.
configured=$(sed -n 's/^CMAKE_INSTALL_PREFIX:PATH=//p' "$build/CMakeCache.txt")
prefix=$staging$configured
DESTDIR=$staging cmake --install "$build" >"$staging/install.log" 2>&1 || {
  cat "$staging/install.log" >&2
  echo "install_test: cmake --install failed" >&2
  exit 1
}
outside=$(grep -oE '(Installing|Up-to-date): [^ ]*' "$staging/install.log" |
  grep -vE "(Installing|Up-to-date): $staging/" || true)
if [ -n "$outside" ]; then
  echo "install_test: installed outside $staging: $outside" >&2
  exit 1
fi
share=$prefix/share/nmr_deliberation
lib=$prefix/lib/nmr_deliberation
for path in "$lib/decision_node" "$lib/auv_sim_node" "$lib/ffplan" \
            "$lib/ffplan_serve" "$lib/mission_monitor" \
            "$lib/start_after_subscribers" "$lib/mission_report" \
            "$share/package.xml" "$share/launch/fleet.launch" \
            "$share/config/decision_node.yaml" "$share/rules/nmr" \
            "$share/rules/auv" "$share/pddl/auv_domain.pddl"; do
  if [ ! -e "$path" ]; then
    echo "install_test: ${path#"$prefix"/} is not installed" >&2
    exit 1
  fi
done
cp "$build/devel/lib/nmr_deliberation/mission_checker" "$lib/"

# A clean environment: PATH without the caller's additions, the prefix's
# setup.bash alone.
env -i HOME="$HOME" PATH=/usr/bin:/bin LANG=C.UTF-8 \
  ROS_HOSTNAME=localhost ROS_HOME="$ros_home" \
  bash -c '
    set -e
    source "$1/setup.bash"
    case ":$ROS_PACKAGE_PATH:" in
      *":$2:"*) echo "install_test: the source folder is on ROS_PACKAGE_PATH" >&2
                exit 1 ;;
    esac
    found=$(rospack find nmr_deliberation)
    if [ "$found" != "$1/share/nmr_deliberation" ]; then
      echo "install_test: rospack finds nmr_deliberation in $found" >&2
      exit 1
    fi
    node=$(rosrun --prefix echo nmr_deliberation decision_node </dev/null)
    case "$node" in
      "$1"/*) ;;
      *) echo "install_test: rosrun finds decision_node at $node" >&2; exit 1 ;;
    esac
    # Not --text: with it rostest ignores the checker'"'"'s verdict.
    rostest "$2/test/rostest/water_ingress.test"
  ' install_test "$prefix" "$root"
echo "install_test: the water ingress scenario passed from the install space"
