<!--
  The AUV transect mission in simulation: the simulated AUV skill layer
  (launch/sim.launch: auv_sim_node, which publishes /clock) and the decision
  node (launch/decision.launch), on simulated time. For a real skill layer,
  launch decision.launch alone. In a <group ns="..."> every topic but
  /clock and /diagnostics is in that namespace; launch/fleet.launch runs
  several vehicles in this way (doc/fleet.md).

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
  <!-- true: the simulator publishes /clock; false: it follows another's -->
  <arg name="publish_clock" default="true"/>
  <!-- JSON-lines trace of the Decision records; empty: none -->
  <arg name="trace_file" default=""/>
  <!-- the other parameters of config/decision_node.yaml; empty: the file's value -->
  <arg name="nmr_dir" default=""/>
  <arg name="domain" default=""/>
  <arg name="planner_command" default=""/>
  <arg name="planner_mode" default=""/>
  <arg name="planner_timeout" default=""/>
  <arg name="max_observation_age" default=""/>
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
  <arg name="monitor" default="false"/>
  <arg name="monitor_time_limit" default="900"/>
  <!-- false: the monitor's end does not end the launch (a fleet's vehicles) -->
  <arg name="monitor_required" default="true"/>
  <!-- where the monitor writes the skill statuses (JSON lines); empty: none -->
  <arg name="skills_file" default=""/>
  <!-- output of the two nodes: log (files under ROS_HOME) or screen -->
  <arg name="output" default="log"/>

  <!-- The simulated AUV starts once these observers (comma separated,
       NODE or NODE@NAMESPACE, see scripts/start_after_subscribers)
       subscribe to the statuses and the decisions, so that they see the
       whole run. Empty: at once. -->
  <arg name="sim_waits_for" default="$(eval 'mission_monitor' if str(monitor).lower() == 'true' else '')"/>

  <include file="$(dirname)/sim.launch">
    <arg name="mission_file" value="$(arg mission_file)"/>
    <arg name="scenario_file" value="$(arg scenario_file)"/>
    <arg name="vehicle_file" value="$(arg vehicle_file)"/>
    <arg name="time_scale" value="$(arg time_scale)"/>
    <arg name="publish_clock" value="$(arg publish_clock)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="launch_prefix" value="$(eval '' if sim_waits_for == '' else 'rosrun nmr_deliberation start_after_subscribers ' + sim_waits_for)"/>
  </include>

  <include file="$(dirname)/decision.launch">
    <arg name="mission" value="$(arg mission_file)"/>
    <arg name="rules_dir" value="$(arg rules)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="trace_file" value="$(arg trace_file)"/>
    <arg name="nmr_dir" value="$(arg nmr_dir)"/>
    <arg name="domain" value="$(arg domain)"/>
    <arg name="planner_command" value="$(arg planner_command)"/>
    <arg name="planner_mode" value="$(arg planner_mode)"/>
    <arg name="planner_timeout" value="$(arg planner_timeout)"/>
    <arg name="max_observation_age" value="$(arg max_observation_age)"/>
    <arg name="diagnostics_window" value="$(arg diagnostics_window)"/>
    <arg name="trace_max_size" value="$(arg trace_max_size)"/>
    <arg name="clock_timeout" value="$(arg clock_timeout)"/>
    <arg name="fallback_error_cycles" value="$(arg fallback_error_cycles)"/>
    <arg name="watch_rules" value="$(arg watch_rules)"/>
    <arg name="reload_check_cycles" value="$(arg reload_check_cycles)"/>
    <arg name="reload_timeout" value="$(arg reload_timeout)"/>
    <arg name="status_timeout" value="$(arg status_timeout)"/>
    <arg name="status_timeout_wall" value="$(arg status_timeout_wall)"/>
    <arg name="contract" value="$(arg contract)"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <node if="$(arg monitor)" pkg="nmr_deliberation" type="mission_monitor"
        name="mission_monitor" required="$(arg monitor_required)"
        output="screen" clear_params="true">
    <param name="time_limit" value="$(arg monitor_time_limit)" type="double"/>
    <param name="skills_file" value="$(arg skills_file)" type="str"/>
  </node>
</launch>
