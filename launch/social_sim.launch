<!-- The built-in simulated world alone: /clock, TF, /odom, /scan, /map, /sim/people, /camera_people.
     roslaunch launch/social_sim.launch scenario:=$(rospack find social_sim)/worlds/crowd_hall.yaml rviz:=true
     Everything that listens must use simulated time: /use_sim_time is set here. -->
<launch>
  <!-- Nodes on loopback unless the user set ROS_IP (a set ROS_HOSTNAME wins over ROS_IP anyway): ROS 1 has
       no authentication (README, "Security"). The master roslaunch starts follows the caller's own
       environment (`make demo` / `make test` set ROS_IP=127.0.0.1 through tools/ros_env.sh). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="scenario" default="$(find social_sim)/worlds/corridor_standing_person.yaml"
       doc="scenario YAML (see social_sim/worlds)"/>
  <arg name="real_time_factor" default="1.0" doc="simulated s per wall s; 0 = as fast as possible"/>
  <arg name="seed" default="-1" doc="random seed; -1 = the scenario's seed"/>
  <arg name="exit_at_time_limit" default="false" doc="stop the simulator at the scenario's time limit"/>
  <arg name="rviz" default="false" doc="open rviz with config/social_sim.rviz"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="social_sim" type="simulator" name="simulator" output="screen" required="true">
    <rosparam command="load" file="$(find social_sim)/config/simulator.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="exit_at_time_limit" value="$(arg exit_at_time_limit)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../config/social_sim.rviz"/>
</launch>
