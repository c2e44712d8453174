<!--
  The simulated AUV alone, on simulated time (for trying the skill layer by
  hand, e.g. with rostopic pub skill_layer/trigger ...). Parameters:
  config/auv_sim_node.yaml, then the arguments below; an empty argument
  keeps the file's value. The vehicle's own are in config/auv_sim.yaml.
  Its topics are relative to the namespace it is launched in, but /clock.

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
  <arg name="time_scale" default=""/>
  <!-- simulated seconds per step; between two publications of the resources and data -->
  <arg name="step" default=""/>
  <arg name="publish_period" default=""/>
  <!-- true: this simulator publishes /clock; false: it follows another
       node's /clock (one clock per ROS graph, doc/fleet.md) -->
  <arg name="publish_clock" default=""/>
  <arg name="launch_prefix" default=""/>
  <arg name="machine" default=""/>
  <arg name="output" default="screen"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="nmr_deliberation" type="auv_sim_node" name="auv_sim"
        required="true" output="$(arg output)" clear_params="true"
        launch-prefix="$(arg launch_prefix)" machine="$(arg machine)">
    <rosparam command="load" file="$(find nmr_deliberation)/config/auv_sim_node.yaml"/>
    <param name="mission" value="$(arg mission_file)"/>
    <param name="scenario" value="$(arg scenario_file)"/>
    <param name="vehicle" value="$(arg vehicle_file)"/>
    <param if="$(eval time_scale != '')" name="time_scale" value="$(arg time_scale)" type="double"/>
    <param if="$(eval step != '')" name="step" value="$(arg step)" type="double"/>
    <param if="$(eval publish_period != '')" name="publish_period" value="$(arg publish_period)" type="double"/>
    <param if="$(eval publish_clock != '')" name="publish_clock" value="$(arg publish_clock)" type="bool"/>
  </node>
</launch>
