<!--
  The simulated AUV alone, on simulated time (for trying the skill layer by
  hand, e.g. with rostopic pub /skill_layer/trigger ...).

    roslaunch nmr_deliberation sim.launch scenario:=paper_run time_scale:=10
-->
<launch>
  <!-- config/missions/$(arg mission).yaml -->
  <arg name="mission" default="two_transects"/>
  <!-- config/scenarios/$(arg scenario).yaml -->
  <arg name="scenario" default="nominal"/>
  <!-- simulated seconds per wall-clock second -->
  <arg name="time_scale" default="1.0"/>
  <arg name="output" default="screen"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="nmr_deliberation" type="auv_sim_node" name="auv_sim"
        required="true" output="$(arg output)">
    <param name="mission" value="$(find nmr_deliberation)/config/missions/$(arg mission).yaml"/>
    <param name="scenario" value="$(find nmr_deliberation)/config/scenarios/$(arg scenario).yaml"/>
    <param name="vehicle" value="$(find nmr_deliberation)/config/auv_sim.yaml"/>
    <param name="time_scale" value="$(arg time_scale)" type="double"/>
  </node>
</launch>
