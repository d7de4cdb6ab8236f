<!-- human_tracker: LiDAR leg detector + RGB-D MoveNet pose detector + asynchronous Kalman fusion.

     scan ──leg_detector──> legs ──┐
     colour+depth+camera_info ──pose_detector──> camera_people ──┴──fusion──> people (fixed_frame)

     Parameters come from config/{leg_detector,pose_detector,fusion}.yaml; every topic is an arg.
     Example: roslaunch launch/human_tracker.launch pose_model:=/path/movenet.onnx
              roslaunch launch/human_tracker.launch use_pose_detector:=false     (LiDAR only) -->
<launch>
  <arg name="scan_topic" default="scan" doc="sensor_msgs/LaserScan input of the leg detector"/>
  <arg name="color_topic" default="camera/color/image_raw" doc="colour image of the pose detector"/>
  <arg name="depth_topic" default="camera/aligned_depth_to_color/image_raw"
       doc="depth image aligned to the colour image (16UC1 mm or 32FC1 m)"/>
  <arg name="camera_info_topic" default="camera/color/camera_info" doc="colour camera_info"/>
  <arg name="legs_topic" default="legs" doc="leg detector output (human_tracker/Detections)"/>
  <arg name="camera_people_topic" default="camera_people"
       doc="pose detector output (human_tracker/Detections)"/>
  <arg name="people_topic" default="people" doc="fused tracks (human_tracker/People)"/>
  <arg name="fixed_frame" default="odom" doc="frame the fusion tracker runs and publishes in"/>
  <arg name="use_pose_detector" default="true" doc="false: run LiDAR-only (no camera, no model)"/>
  <arg name="pose_model" default="" doc="MoveNet ONNX file (overrides model_path of the YAML)"/>
  <arg name="config_dir" default="$(find human_tracker)/../config" doc="directory of the YAMLs"/>
  <arg name="respawn" default="false" doc="roslaunch respawns the three nodes when they exit (fault injection)"/>
  <arg name="respawn_delay" default="1.0" doc="wall s before a respawn"/>
  <arg name="machine" default="" doc="roslaunch machine of the three nodes (declared by the includer); empty: local"/>

  <node pkg="human_tracker" type="leg_detector" name="leg_detector" output="screen" machine="$(arg machine)"
        respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)">
    <rosparam command="load" file="$(arg config_dir)/leg_detector.yaml"/>
    <remap from="scan" to="$(arg scan_topic)"/>
    <remap from="legs" to="$(arg legs_topic)"/>
  </node>

  <node if="$(arg use_pose_detector)" pkg="human_tracker" type="pose_detector" name="pose_detector"
        output="screen" machine="$(arg machine)"
        respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)">
    <rosparam command="load" file="$(arg config_dir)/pose_detector.yaml"/>
    <param if="$(eval pose_model != '')" name="model_path" value="$(arg pose_model)"/>
    <remap from="camera/color/image_raw" to="$(arg color_topic)"/>
    <remap from="camera/aligned_depth_to_color/image_raw" to="$(arg depth_topic)"/>
    <remap from="camera/color/camera_info" to="$(arg camera_info_topic)"/>
    <remap from="camera_people" to="$(arg camera_people_topic)"/>
    <remap from="legs" to="$(arg legs_topic)"/>
    <remap from="people" to="$(arg people_topic)"/>
  </node>

  <node pkg="human_tracker" type="fusion" name="fusion" output="screen" machine="$(arg machine)"
        respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)">
    <rosparam command="load" file="$(arg config_dir)/fusion.yaml"/>
    <param name="fixed_frame" value="$(arg fixed_frame)"/>
    <remap from="legs" to="$(arg legs_topic)"/>
    <remap from="camera_people" to="$(arg camera_people_topic)"/>
    <remap from="people" to="$(arg people_topic)"/>
  </node>
</launch>
