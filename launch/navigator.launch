<launch>
  <!-- dwa_social navigator: Debian's stand-in for move_base (action `move_base`, topic
       `move_base_simple/goal`, publishes `cmd_vel`). Needs /map, TF map -> odom -> base_link, `odom`,
       `scan` and (optionally) people (human_tracker/People: the local costmap's social layer reads its own
       `people_topic`, the DWA's people prediction the node's `people_topic`; keep them the same). -->
  <arg name="config" default="$(dirname)/../config/navigator.yaml"/>
  <arg name="odom_topic" default="odom"/>
  <arg name="scan_topic" default="scan"/>
  <arg name="cmd_vel_topic" default="cmd_vel"/>
  <arg name="people_topic" default="people" doc="human_tracker/People for the DWA's people prediction"/>
  <arg name="launch_prefix" default="$(optenv NAVIGATOR_LAUNCH_PREFIX)"
       doc="e.g. 'gdb -batch -ex run -ex bt --args' (or env NAVIGATOR_LAUNCH_PREFIX) to debug a crash"/>
  <arg name="machine" default="" doc="roslaunch machine to run on (declared by the includer); empty: local"/>
  <node pkg="dwa_social" type="navigator" name="navigator" output="screen" required="true"
        launch-prefix="$(arg launch_prefix)" machine="$(arg machine)">
    <rosparam command="load" file="$(arg config)"/>
    <param name="people_topic" value="$(arg people_topic)"/>
    <remap from="odom" to="$(arg odom_topic)"/>
    <remap from="scan" to="$(arg scan_topic)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>
  </node>
</launch>
