<?xml version="1.0"?>
<package format="3">
  <name>nmr_deliberation</name>
  <version>0.1.0</version>
  <description>
    Deliberative layer for autonomous robots with incomplete or contradictory
    information: observations from a skill layer feed a normal default theory
    evaluated by an embedded SWI-Prolog engine; its extension either orders a
    safety action at once or yields goals and a state for an FF-style PDDL
    planner, whose first action is verified against the theory before it is
    sent to the skill layer. Ships the planner (ffplan), a simulated AUV and a
    marine-biology transect mission.
  </description>
  <maintainer email="nmr-deliberation@example.org">nmr_deliberation maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <!-- test/unit/package/dependencies_test.py compares these with the
       find_package calls of CMakeLists.txt and cmake/, with the imports of
       the Python scripts, and with scripts/debian-packages.txt. -->
  <build_depend>message_generation</build_depend>
  <build_depend>pkg-config</build_depend>

  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>std_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>yaml-cpp</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <depend>swi-prolog</depend>
  <!-- include/nmr_deliberation/sim/*.h include <Eigen/Core> -->
  <build_export_depend>eigen</build_export_depend>
  <build_depend>eigen</build_depend>

  <exec_depend>message_runtime</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <!-- the launch files start start_after_subscribers with rosrun -->
  <exec_depend>rosbash</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- scripts/bag_to_trace reads bags of ~decision messages -->
  <exec_depend>rosbag</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>gmock</test_depend>
  <!-- the ASP differential test of the extension search -->
  <test_depend>clingo</test_depend>
</package>
