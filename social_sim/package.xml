<?xml version="1.0"?>
<package format="2">
  <name>social_sim</name>
  <version>0.1.0</version>
  <description>
    The built-in simulated world for social navigation: legged pedestrians (waypoint scripts and social
    force, two-leg gait), a differential-drive robot, LiDAR ray casting (LD19 defaults) and RGB-D person
    detector emulation (D435i noise model), deterministic for a seed, with a ROS node publishing /clock,
    TF, /odom, /scan, /map, ground-truth people and camera detections.
  </description>
  <maintainer email="dev@social-nav.invalid">Social navigation team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>human_tracker</depend>
  <depend>social_common</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>tf2_msgs</test_depend>
</package>
