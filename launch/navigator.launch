<launch>
  <!-- dwa_social navigator: Debian's stand-in for move_base (action `move_base`, topic
       `move_base_simple/goal`, publishes `cmd_vel`). Needs /map, TF map -> odom -> base_link, `odom`,
       `scan` and (optionally) /people. -->
  <arg name="config" default="$(dirname)/../config/navigator.yaml"/>
  <arg name="odom_topic" default="odom"/>
  <arg name="scan_topic" default="scan"/>
  <arg name="cmd_vel_topic" default="cmd_vel"/>
  <node pkg="dwa_social" type="navigator" name="navigator" output="screen" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <remap from="odom" to="$(arg odom_topic)"/>
    <remap from="scan" to="$(arg scan_topic)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>
  </node>
</launch>
