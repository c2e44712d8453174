<!--
  The mission on two machines, one master: the vehicle runs its skill layer
  (here the simulated AUV) and the decision node; the operator's machine
  ashore runs the master, this roslaunch and mission_monitor. See
  doc/fleet.md for the network set-up (ROS_MASTER_URI, ROS_HOSTNAME, the
  env-loader script) and what to run ashore.

    roslaunch nmr_deliberation vehicle_and_shore.launch \
        vehicle_address:=auv1.local shore_address:=ops.local \
        vehicle_env_loader:=/home/auv/nmr_env.sh vehicle_user:=auv

  roslaunch starts the vehicle's nodes over SSH (the vehicle must know the
  shore machine's host key); an address of 127/8 or of this machine runs
  them here, which is how test/rostest/vehicle_and_shore.test tries the
  file on one machine: 127.0.0.2 plays the vehicle, 127.0.0.3 the shore.
  Each side's nodes advertise their machine's address (ROS_HOSTNAME), so
  that every node can reach every other one.
-->
<launch>
  <!-- host name or address of the vehicle, as the shore machine reaches it -->
  <arg name="vehicle_address"/>
  <!-- host name or address of the shore machine, as the vehicle reaches it -->
  <arg name="shore_address"/>
  <!-- a script on the vehicle that sources its setup.bash, then runs its
       arguments (exec "$@"); empty: the SSH login's environment -->
  <arg name="vehicle_env_loader" default=""/>
  <!-- user to log in as on the vehicle; empty: this user -->
  <arg name="vehicle_user" default=""/>
  <arg name="scenario" default="paper_run"/>
  <arg name="mission" default="two_transects"/>
  <arg name="time_scale" default="20"/>
  <!-- the decision node's trace, a path on the vehicle; empty: none -->
  <arg name="trace_file" default=""/>
  <arg name="monitor" default="true"/>
  <!-- observers the simulator waits for (NODE@NAMESPACE,...) -->
  <arg name="sim_waits_for" default="$(eval '/mission_monitor@/' if str(monitor).lower() == 'true' else '')"/>
  <arg name="output" default="log"/>

  <machine name="vehicle" address="$(arg vehicle_address)"
           env-loader="$(arg vehicle_env_loader)" user="$(arg vehicle_user)"/>
  <machine name="shore" address="$(arg shore_address)"/>

  <param name="/use_sim_time" value="true"/>

  <group>
    <env name="ROS_HOSTNAME" value="$(arg vehicle_address)"/>
    <include file="$(dirname)/sim.launch">
      <arg name="mission" value="$(arg mission)"/>
      <arg name="scenario" value="$(arg scenario)"/>
      <arg name="time_scale" value="$(arg time_scale)"/>
      <arg name="machine" value="vehicle"/>
      <arg name="output" value="$(arg output)"/>
      <arg name="launch_prefix" value="$(eval '' if sim_waits_for == '' else 'rosrun nmr_deliberation start_after_subscribers ' + sim_waits_for)"/>
    </include>
    <include file="$(dirname)/decision.launch">
      <arg name="mission" value="$(find nmr_deliberation)/config/missions/$(arg mission).yaml"/>
      <arg name="trace_file" value="$(arg trace_file)"/>
      <arg name="machine" value="vehicle"/>
      <arg name="output" value="$(arg output)"/>
    </include>
  </group>

  <group if="$(arg monitor)">
    <env name="ROS_HOSTNAME" value="$(arg shore_address)"/>
    <node pkg="nmr_deliberation" type="mission_monitor" name="mission_monitor"
          machine="shore" required="true" output="screen" clear_params="true"/>
  </group>
</launch>
