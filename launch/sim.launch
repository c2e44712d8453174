<!--
  The simulated AUV alone, on simulated time (for trying the skill layer by
  hand, e.g. with rostopic pub skill_layer/trigger ...). Its parameters are
  documented in include/nmr_deliberation/node/auv_sim_node.h and
  doc/simulator.md; the vehicle's own in config/auv_sim.yaml. Its topics
  are relative to the namespace it is launched in, but /clock.

    roslaunch nmr_deliberation sim.launch scenario:=paper_run time_scale:=10
-->
<launch>
  <!-- config/missions/$(arg mission).yaml -->
  <arg name="mission" default="two_transects"/>
  <arg name="mission_file" default="$(find nmr_deliberation)/config/missions/$(arg mission).yaml"/>
  <!-- config/scenarios/$(arg scenario).yaml: the events the simulator injects -->
  <arg name="scenario" default="nominal"/>
  <arg name="scenario_file" default="$(find nmr_deliberation)/config/scenarios/$(arg scenario).yaml"/>
  <arg name="vehicle_file" default="$(find nmr_deliberation)/config/auv_sim.yaml"/>
  <!-- simulated seconds per wall-clock second -->
  <arg name="time_scale" default="1.0"/>
  <!-- simulated seconds per step; between two publications of the resources and data -->
  <arg name="step" default="0.05"/>
  <arg name="publish_period" default="0.2"/>
  <!-- true: this simulator publishes /clock; false: it follows another
       node's /clock (one clock per ROS graph, doc/fleet.md) -->
  <arg name="publish_clock" default="true"/>
  <arg name="launch_prefix" default=""/>
  <arg name="machine" default=""/>
  <arg name="output" default="screen"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="nmr_deliberation" type="auv_sim_node" name="auv_sim"
        required="true" output="$(arg output)" clear_params="true"
        launch-prefix="$(arg launch_prefix)" machine="$(arg machine)">
    <param name="mission" value="$(arg mission_file)"/>
    <param name="scenario" value="$(arg scenario_file)"/>
    <param name="vehicle" value="$(arg vehicle_file)"/>
    <param name="time_scale" value="$(arg time_scale)" type="double"/>
    <param name="step" value="$(arg step)" type="double"/>
    <param name="publish_period" value="$(arg publish_period)" type="double"/>
    <param name="publish_clock" value="$(arg publish_clock)" type="bool"/>
  </node>
</launch>
