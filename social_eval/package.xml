<?xml version="1.0"?>
<package format="2">
  <name>social_eval</name>
  <version>0.1.0</version>
  <description>
    End-to-end evaluation of the social navigation stack: an episode recorder (goal through the
    move_base action, ground truth from social_sim), social metrics (outcome, time to goal, path
    length, closest approach, personal-space intrusion, discomfort frequency, jerk, omega sign flips,
    controller cycle time), a scenario runner with the social-layer ablation, plots, a soak run and the
    paper's two scenarios as rostests.
  </description>
  <maintainer email="dev@social-nav.invalid">Social navigation team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>human_tracker</exec_depend>
  <exec_depend>social_sim</exec_depend>
  <exec_depend>social_layer</exec_depend>
  <exec_depend>dwa_social</exec_depend>
  <exec_depend>social_common</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rosnode</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <test_depend>rostest</test_depend>
</package>
