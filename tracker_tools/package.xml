<?xml version="1.0"?>
<package format="2">
  <name>tracker_tools</name>
  <version>0.1.0</version>
  <description>
    Offline training and evaluation of human_tracker on social_sim, the one package that needs both
    (so neither depends on the other's tools): simulated leg-training recordings labelled from the
    true leg circles, the leg classifier's training and real-data evaluation scripts
    (train_leg_classifier, evaluate_legs_real), fused vs LiDAR-only vs camera-only tracking on
    social_sim scenarios (evaluate_sim) and the leg detector benchmark. ROS-free; no nodes.
  </description>
  <maintainer email="dev@social-nav.invalid">Social navigation team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>human_tracker</exec_depend>
  <exec_depend>social_sim</exec_depend>
  <exec_depend>social_common</exec_depend>
</package>
