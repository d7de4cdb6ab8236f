<!-- The navigation half of the graph, shared by launch/sim_demo.launch and launch/robot.launch:
     dwa_social's navigator (move_base stand-in, launch/navigator.launch + config/navigator.yaml) with
     the social layer in both costmaps, its personal-space parameters from config/social_layer.yaml
     (the very file the evaluation reads), and rviz markers of every person's personal space. -->
<launch>
  <arg name="social" default="true"
       doc="false (ablation): the social layer of both costmaps is disabled and the DWA gets no people"/>
  <arg name="people_topic" default="/people" doc="human_tracker/People the social layer draws"/>
  <arg name="scan_topic" default="scan" doc="LaserScan of the navigator's scan watchdog"/>
  <arg name="draw_moving_people" default="false"
       doc="true: both costmaps draw walkers' eggs too (the social layer's own default), as they are without the DWA's prediction"/>
  <arg name="markers" default="false" doc="publish personal-space contours on /personal_space_markers/markers"/>
  <arg name="config_dir" default="$(dirname)/../../config"/>
  <arg name="machine" default="" doc="roslaunch machine of the navigator and the markers (declared by the includer)"/>

  <include file="$(arg config_dir)/../launch/navigator.launch">
    <arg name="scan_topic" value="$(arg scan_topic)"/>
    <arg name="machine" value="$(arg machine)"/>
  </include>
  <!-- After the navigator's own YAML, so these win: the same personal-space model in both costmaps. -->
  <rosparam command="load" file="$(arg config_dir)/social_layer.yaml" ns="/navigator/global_costmap/social_layer"/>
  <rosparam command="load" file="$(arg config_dir)/social_layer.yaml" ns="/navigator/local_costmap/social_layer"/>
  <param name="/navigator/global_costmap/social_layer/enabled" value="$(arg social)"/>
  <param name="/navigator/local_costmap/social_layer/enabled" value="$(arg social)"/>
  <!-- Walkers are planned around by the DWA's prediction (predicted_social, passing, evasion: each walker
       advanced along its velocity), so the costmaps draw standing people only: a walker's egg drawn
       where he stands at update time covers where he no longer is when the robot gets there, and
       swung the global route and the local scores from side to side in a crowd (session 7). -->
  <param name="/navigator/global_costmap/social_layer/draw_moving_people" value="$(arg draw_moving_people)"/>
  <param name="/navigator/local_costmap/social_layer/draw_moving_people" value="$(arg draw_moving_people)"/>
  <!-- The DWA's own people prediction: the ablation turns it off too (an unused topic), so social:=false
       is the plain DWA for which people are only obstacles in the scan. -->
  <param name="/navigator/people_topic" value="$(eval people_topic if social else '/social_eval/no_people')"/>
  <param name="/navigator/global_costmap/social_layer/people_topic" value="$(arg people_topic)"/>
  <param name="/navigator/local_costmap/social_layer/people_topic" value="$(arg people_topic)"/>

  <node if="$(arg markers)" pkg="social_eval" type="personal_space_markers" name="personal_space_markers"
        machine="$(arg machine)">
    <param name="social_layer_config" value="$(arg config_dir)/social_layer.yaml"/>
    <param name="eval_config" value="$(arg config_dir)/social_eval.yaml"/>
    <remap from="people" to="$(arg people_topic)"/>
  </node>
</launch>
