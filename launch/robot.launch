<!-- The same graph on a real robot: LD19 LiDAR on `scan`, RealSense D435i colour + aligned depth +
     camera_info, MoveNet pose detector + leg detector + fusion, navigator with the social layer in both
     costmaps. No simulator: real time, a map file, and a localisation (or the identity map -> odom).

     Start the sensor drivers first (they are not part of this workspace), e.g.
       roslaunch ldlidar_stl_ros ld19.launch                 # publishes `scan` in frame `laser`
       roslaunch realsense2_camera rs_camera.launch align_depth:=true
     and the base driver (subscribes `cmd_vel`, publishes `odom` and TF odom -> base_link). Then
       roslaunch launch/robot.launch map:=/path/map.yaml pose_model:=/path/movenet.onnx
           calibration:=/path/camera_lidar_calibration.yaml
     The calibration YAML is what human_tracker's calibrate_camera_lidar writes (laser -> camera_link).
     Check the graph without a robot: roslaunch with the nodes option (see social_eval/README).

     Two computers (optional, ROS 1 <machine>s): perception_address:=<host> runs the leg detector, the pose
     detector and fusion (and the robot-fixed TFs: base -> laser, calibration) there; planning_address:=<host>
     runs map_publisher, map -> odom, the navigator and the personal-space markers there. Empty (the
     default): this computer. roslaunch starts the remote nodes over ssh (key in authorized_keys, host in
     known_hosts; user from *_user or ~/.ssh/config) through the env-loader, by default this workspace's
     tools/env_loader.sh at the same path on the remote computer, which sets ROS_IP to that computer's
     address towards the master. See README "Running on a robot" and "Security". -->
<launch>
  <arg name="map" doc="map_server map YAML (published latched on /map by social_eval's map_publisher)"/>
  <arg name="pose_model" doc="MoveNet ONNX file for the pose detector"/>
  <arg name="calibration" default="$(dirname)/../config/camera_lidar_calibration.yaml"
       doc="camera-LiDAR calibration YAML from calibrate_camera_lidar (laser -> camera_link)"/>
  <arg name="scan_topic" default="/scan" doc="LD19 sensor_msgs/LaserScan"/>
  <arg name="color_topic" default="/camera/color/image_raw" doc="RealSense colour image"/>
  <arg name="depth_topic" default="/camera/aligned_depth_to_color/image_raw" doc="depth aligned to colour"/>
  <arg name="camera_info_topic" default="/camera/color/camera_info" doc="colour camera_info"/>
  <arg name="social" default="true" doc="false: the social layer is disabled in both costmaps"/>
  <arg name="draw_moving_people" default="false"
       doc="true: the navigator's costmaps draw walkers' eggs too; false: standing people only, walkers left to the DWA's prediction"/>
  <arg name="rviz" default="false" doc="open rviz with config/sim_demo.rviz"/>
  <arg name="static_map_to_odom" default="true"
       doc="publish an identity map -> odom (no localisation); false when amcl or similar runs"/>
  <!-- base_link -> laser mount (m, rad), as static_transform_publisher's x y z yaw pitch roll -->
  <arg name="laser_pose" default="0 0 0.2 0 0 0" doc="laser in base_link: x y z yaw pitch roll"/>
  <arg name="perception_address" default=""
       doc="host or IP of the perception computer (leg detector, pose detector, fusion); empty: this computer"/>
  <arg name="perception_user" default="" doc="ssh user there; empty: ~/.ssh/config or the local user name"/>
  <arg name="perception_env_loader" default="$(dirname)/../tools/env_loader.sh"
       doc="env-loader script on the perception computer (path there)"/>
  <arg name="planning_address" default=""
       doc="host or IP of the planning computer (map, navigator, markers); empty: this computer"/>
  <arg name="planning_user" default="" doc="ssh user there; empty: ~/.ssh/config or the local user name"/>
  <arg name="planning_env_loader" default="$(dirname)/../tools/env_loader.sh"
       doc="env-loader script on the planning computer (path there)"/>
  <!-- machine attribute of each half: "" = the computer roslaunch runs on -->
  <arg name="perception_machine" value="$(eval 'perception' if perception_address != '' else '')"/>
  <arg name="planning_machine" value="$(eval 'planning' if planning_address != '' else '')"/>
  <machine if="$(eval perception_address != '')" name="perception" address="$(arg perception_address)"
           user="$(arg perception_user)" env-loader="$(arg perception_env_loader)" default="never"/>
  <machine if="$(eval planning_address != '')" name="planning" address="$(arg planning_address)"
           user="$(arg planning_user)" env-loader="$(arg planning_env_loader)" default="never"/>

  <param name="/use_sim_time" value="false"/>

  <node pkg="social_eval" type="map_publisher" name="map_publisher" required="true" machine="$(arg planning_machine)">
    <param name="map" value="$(arg map)"/>
  </node>
  <node if="$(arg static_map_to_odom)" pkg="tf" type="static_transform_publisher" name="map_to_odom"
        machine="$(arg planning_machine)"
        args="0 0 0 0 0 0 map odom 100"/>
  <node pkg="tf" type="static_transform_publisher" name="base_to_laser" machine="$(arg perception_machine)"
        args="$(arg laser_pose) base_link laser 100"/>
  <node pkg="social_eval" type="calibration_tf" name="calibration_tf" machine="$(arg perception_machine)">
    <param name="calibration" value="$(arg calibration)"/>
  </node>

  <include file="$(dirname)/human_tracker.launch">
    <arg name="use_pose_detector" value="true"/>
    <arg name="pose_model" value="$(arg pose_model)"/>
    <arg name="scan_topic" value="$(arg scan_topic)"/>
    <arg name="color_topic" value="$(arg color_topic)"/>
    <arg name="depth_topic" value="$(arg depth_topic)"/>
    <arg name="camera_info_topic" value="$(arg camera_info_topic)"/>
    <arg name="people_topic" value="/people"/>
    <arg name="fixed_frame" value="odom"/>
    <arg name="machine" value="$(arg perception_machine)"/>
  </include>

  <include file="$(find social_eval)/launch/social_navigation.launch">
    <arg name="social" value="$(arg social)"/>
    <arg name="people_topic" value="/people"/>
    <arg name="scan_topic" value="$(arg scan_topic)"/>
    <arg name="markers" value="$(arg rviz)"/>
    <arg name="draw_moving_people" value="$(arg draw_moving_people)"/>
    <arg name="machine" value="$(arg planning_machine)"/>
  </include>
  <!-- navigator.yaml's obstacle source reads /scan; follow the scan_topic arg. -->
  <param name="/navigator/local_costmap/obstacle_layer/scan/topic" value="$(arg scan_topic)"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../config/sim_demo.rviz"/>
</launch>
