<!--
  The AUV transect mission in simulation: the simulated AUV skill layer
  (auv_sim_node, which publishes /clock) and the decision node, on simulated
  time. For a real skill layer, launch decision.launch alone.

    roslaunch nmr_deliberation mission.launch scenario:=water_ingress

  monitor:=true adds mission_monitor, which ends the launch (required) when
  the mission is over: mission complete, the vehicle shut down or surfaced
  after a safety action, a persistent fallback, or monitor_time_limit
  seconds of simulated time.
-->
<launch>
  <!-- config/missions/$(arg mission).yaml, read by both nodes -->
  <arg name="mission" default="two_transects"/>
  <arg name="mission_file" default="$(find nmr_deliberation)/config/missions/$(arg mission).yaml"/>
  <!-- config/scenarios/$(arg scenario).yaml: the events the simulator injects -->
  <arg name="scenario" default="paper_run"/>
  <arg name="scenario_file" default="$(find nmr_deliberation)/config/scenarios/$(arg scenario).yaml"/>
  <arg name="vehicle_file" default="$(find nmr_deliberation)/config/auv_sim.yaml"/>
  <!-- folder of the AUV theory's rule files -->
  <arg name="rules" default="$(find nmr_deliberation)/rules/auv"/>
  <!-- decision cycles per second of simulated time -->
  <arg name="rate" default="1.0"/>
  <!-- simulated seconds per wall-clock second -->
  <arg name="time_scale" default="20"/>
  <!-- JSON-lines trace of the Decision records; empty: none -->
  <arg name="trace_file" default=""/>
  <!-- empty: the values of config/decision_node.yaml -->
  <arg name="planner_command" default=""/>
  <arg name="planner_timeout" default=""/>
  <arg name="monitor" default="false"/>
  <arg name="monitor_time_limit" default="900"/>
  <!-- where the monitor writes the skill statuses (JSON lines); empty: none -->
  <arg name="skills_file" default=""/>
  <!-- output of the two nodes: log (files under ROS_HOME) or screen -->
  <arg name="output" default="log"/>

  <param name="/use_sim_time" value="true"/>

  <!-- The simulated AUV starts once these nodes (comma separated) subscribe
       to the statuses and the decisions, so that they see the whole run.
       Empty: at once. -->
  <arg name="sim_waits_for" default="$(eval '/mission_monitor' if str(monitor).lower() == 'true' else '')"/>
  <arg name="sim_prefix" value="$(eval '' if sim_waits_for == '' else find('nmr_deliberation') + '/scripts/start_after_subscribers ' + sim_waits_for)"/>

  <node pkg="nmr_deliberation" type="auv_sim_node" name="auv_sim"
        required="true" output="$(arg output)" launch-prefix="$(arg sim_prefix)">
    <param name="mission" value="$(arg mission_file)"/>
    <param name="scenario" value="$(arg scenario_file)"/>
    <param name="vehicle" value="$(arg vehicle_file)"/>
    <param name="time_scale" value="$(arg time_scale)" type="double"/>
  </node>

  <node pkg="nmr_deliberation" type="decision_node" name="decision_node"
        required="true" output="$(arg output)">
    <rosparam command="load" file="$(find nmr_deliberation)/config/decision_node.yaml"/>
    <param name="mission" value="$(arg mission_file)"/>
    <param name="rules_dir" value="$(arg rules)"/>
    <param name="rate" value="$(arg rate)" type="double"/>
    <param name="trace_file" value="$(arg trace_file)" type="str"/>
    <param if="$(eval planner_command != '')"
           name="planner_command" value="$(arg planner_command)" type="str"/>
    <param if="$(eval planner_timeout != '')"
           name="planner_timeout" value="$(arg planner_timeout)" type="double"/>
  </node>

  <node if="$(arg monitor)" pkg="nmr_deliberation" type="mission_monitor"
        name="mission_monitor" required="true" output="screen">
    <param name="time_limit" value="$(arg monitor_time_limit)" type="double"/>
    <param name="skills_file" value="$(arg skills_file)" type="str"/>
  </node>
</launch>
