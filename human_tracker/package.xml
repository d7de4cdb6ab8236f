<?xml version="1.0"?>
<package format="2">
  <name>human_tracker</name>
  <version>0.1.0</version>
  <description>
    People detection and tracking for social navigation: leg detection from a 2D LiDAR (clustering,
    geometric features, random forest), person detection from an RGB-D camera (MoveNet on
    onnxruntime), camera-LiDAR ArUco calibration, and an asynchronous Kalman fusion tracker.
    Also defines the Detection/Detections/Person/People messages.
  </description>
  <maintainer email="dev@social-nav.invalid">Social navigation team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>social_common</depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_geometry_msgs</exec_depend>
  <exec_depend>message_filters</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>roslib</test_depend>
  <test_depend>tf2_msgs</test_depend>
</package>
