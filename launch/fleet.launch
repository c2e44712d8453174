<!--
  A fleet of simulated AUVs on one ROS graph: vehicle k (auv1, auv2, ...)
  runs in namespace /auvk with its own simulator, decision node and trace,
  and its own scenario (and mission). One clock: auv1's simulator publishes
  /clock, paced by time_scale; the others follow it (publish_clock false).
  See doc/fleet.md.

    roslaunch nmr_deliberation fleet.launch scenarios:="nominal water_ingress" \
        trace_dir:=/tmp/fleet

  scenarios: one file name of config/scenarios/ per vehicle, blank
  separated; their number is the number of vehicles. missions: one of
  config/missions/ for every vehicle, or one per vehicle.
-->
<launch>
  <arg name="scenarios" default="nominal water_ingress"/>
  <arg name="missions" default="two_transects"/>
  <!-- namespaces: $(arg prefix)1, $(arg prefix)2, ... -->
  <arg name="prefix" default="auv"/>
  <arg name="time_scale" default="20"/>
  <!-- folder of the traces, $(arg trace_dir)/auvk.jsonl; empty: none -->
  <arg name="trace_dir" default=""/>
  <!-- observers the clock's owner waits for before it starts, as
       NODE@NAMESPACE,... (scripts/start_after_subscribers); with
       monitor:=true, every vehicle's mission_monitor. Empty: none. -->
  <arg name="monitor" default="false"/>
  <arg name="sim_waits_for" default="$(eval ','.join(map(lambda i, p=prefix: '/%s%d/mission_monitor@/%s%d' % (p, i, p, i), range(1, len(scenarios.split()) + 1))) if str(monitor).lower() == 'true' else '')"/>
  <arg name="monitor_time_limit" default="900"/>
  <arg name="output" default="log"/>

  <include file="$(dirname)/fleet_vehicle.launch">
    <arg name="index" value="1"/>
    <arg name="scenarios" value="$(arg scenarios)"/>
    <arg name="missions" value="$(arg missions)"/>
    <arg name="prefix" value="$(arg prefix)"/>
    <arg name="time_scale" value="$(arg time_scale)"/>
    <arg name="trace_dir" value="$(arg trace_dir)"/>
    <arg name="monitor" value="$(arg monitor)"/>
    <arg name="monitor_time_limit" value="$(arg monitor_time_limit)"/>
    <arg name="sim_waits_for" value="$(arg sim_waits_for)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
