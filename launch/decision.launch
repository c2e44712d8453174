<!--
  The decision node alone, for a skill layer started elsewhere (a real
  robot's, or auv_sim_node). Parameters: config/decision_node.yaml, then
  the arguments below, one per parameter of that file; an empty argument
  keeps the file's value. The node's topics and services are relative to
  the namespace it is launched in (doc/fleet.md), e.g. skill_layer/status
  in a <group ns="auv1"> is /auv1/skill_layer/status.

    roslaunch nmr_deliberation decision.launch trace_file:=/tmp/trace.jsonl

  clear_params: the node's private parameters are deleted before each
  start, so that a parameter left on the master by an earlier run (which
  the node would refuse as unknown) does not stop this one.
-->
<launch>
  <arg name="rate" default=""/>
  <arg name="rules_dir" default=""/>
  <arg name="nmr_dir" default=""/>
  <arg name="domain" default=""/>
  <arg name="mission" default=""/>
  <arg name="planner_command" default=""/>
  <arg name="planner_mode" default=""/>
  <arg name="planner_timeout" default=""/>
  <arg name="max_observation_age" default=""/>
  <arg name="trace_file" default=""/>
  <arg name="diagnostics_window" default=""/>
  <arg name="trace_max_size" default=""/>
  <arg name="clock_timeout" default=""/>
  <arg name="fallback_error_cycles" default=""/>
  <arg name="watch_rules" default=""/>
  <arg name="reload_check_cycles" default=""/>
  <arg name="reload_timeout" default=""/>
  <arg name="status_timeout" default=""/>
  <arg name="status_timeout_wall" default=""/>
  <arg name="contract" default=""/>
  <arg name="output" default="screen"/>
  <!-- the machine (a <machine> tag of the including file) to run on; empty: this one -->
  <arg name="machine" default=""/>

  <node pkg="nmr_deliberation" type="decision_node" name="decision_node"
        required="true" output="$(arg output)" clear_params="true"
        machine="$(arg machine)">
    <rosparam command="load" file="$(find nmr_deliberation)/config/decision_node.yaml"/>
    <param if="$(eval rate != '')" name="rate" value="$(arg rate)" type="double"/>
    <param if="$(eval rules_dir != '')" name="rules_dir" value="$(arg rules_dir)" type="str"/>
    <param if="$(eval nmr_dir != '')" name="nmr_dir" value="$(arg nmr_dir)" type="str"/>
    <param if="$(eval domain != '')" name="domain" value="$(arg domain)" type="str"/>
    <param if="$(eval mission != '')" name="mission" value="$(arg mission)" type="str"/>
    <param if="$(eval planner_command != '')" name="planner_command" value="$(arg planner_command)" type="str"/>
    <param if="$(eval planner_mode != '')" name="planner_mode" value="$(arg planner_mode)" type="str"/>
    <param if="$(eval planner_timeout != '')" name="planner_timeout" value="$(arg planner_timeout)" type="double"/>
    <param if="$(eval max_observation_age != '')" name="max_observation_age" value="$(arg max_observation_age)" type="double"/>
    <param if="$(eval trace_file != '')" name="trace_file" value="$(arg trace_file)" type="str"/>
    <param if="$(eval diagnostics_window != '')" name="diagnostics_window" value="$(arg diagnostics_window)" type="int"/>
    <param if="$(eval trace_max_size != '')" name="trace_max_size" value="$(arg trace_max_size)" type="double"/>
    <param if="$(eval clock_timeout != '')" name="clock_timeout" value="$(arg clock_timeout)" type="double"/>
    <param if="$(eval fallback_error_cycles != '')" name="fallback_error_cycles" value="$(arg fallback_error_cycles)" type="int"/>
    <param if="$(eval watch_rules != '')" name="watch_rules" value="$(arg watch_rules)" type="bool"/>
    <param if="$(eval reload_check_cycles != '')" name="reload_check_cycles" value="$(arg reload_check_cycles)" type="int"/>
    <param if="$(eval reload_timeout != '')" name="reload_timeout" value="$(arg reload_timeout)" type="double"/>
    <param if="$(eval status_timeout != '')" name="status_timeout" value="$(arg status_timeout)" type="double"/>
    <param if="$(eval status_timeout_wall != '')" name="status_timeout_wall" value="$(arg status_timeout_wall)" type="double"/>
    <param if="$(eval contract != '')" name="contract" value="$(arg contract)" type="str"/>
  </node>
</launch>
