<!--
  Vehicle $(arg index) of launch/fleet.launch, then (by including itself)
  the vehicles after it. Not meant to be launched alone.
-->
<launch>
  <arg name="index"/>
  <arg name="scenarios"/>
  <arg name="missions"/>
  <arg name="prefix"/>
  <arg name="time_scale"/>
  <arg name="trace_dir"/>
  <arg name="monitor"/>
  <arg name="monitor_time_limit"/>
  <arg name="sim_waits_for"/>
  <arg name="output"/>

  <arg name="count" value="$(eval len(scenarios.split()))"/>
  <arg name="name" value="$(arg prefix)$(arg index)"/>
  <arg name="first" value="$(eval int(index) == 1)"/>

  <group ns="$(arg name)">
    <include file="$(dirname)/mission.launch">
      <arg name="scenario" value="$(eval scenarios.split()[int(index) - 1])"/>
      <arg name="mission" value="$(eval missions.split()[0 if len(missions.split()) == 1 else int(index) - 1])"/>
      <arg name="time_scale" value="$(arg time_scale)"/>
      <arg name="publish_clock" value="$(arg first)"/>
      <arg name="sim_waits_for" value="$(eval sim_waits_for if first else '')"/>
      <arg name="trace_file" value="$(eval '' if trace_dir == '' else trace_dir + '/' + name + '.jsonl')"/>
      <arg name="monitor" value="$(arg monitor)"/>
      <arg name="monitor_required" value="false"/>
      <arg name="monitor_time_limit" value="$(arg monitor_time_limit)"/>
      <arg name="output" value="$(arg output)"/>
    </include>
  </group>

  <include if="$(eval int(index) &lt; int(count))" file="$(dirname)/fleet_vehicle.launch">
    <arg name="index" value="$(eval int(index) + 1)"/>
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
