<?xml version="1.0"?>
<package format="3">
  <name>dwa_social</name>
  <version>0.1.0</version>
  <description>
    The paper's Dynamic Window Approach (Fox et al. 1997: V_s, V_d, braking-distance admissibility V_a,
    heading/dist/velocity objective) on the layered costmap, with the social cost swept over the whole
    trajectory; an A* global planner; the move_base-compatible `navigator` node (Debian has no
    move_base); and a nav_core::BaseLocalPlanner adapter built where the navigation stack exists.
    ROS-free core library + thin ROS glue.
  </description>
  <maintainer email="dev@social-nav.invalid">Social navigation team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>social_layer</depend>
  <depend>human_tracker</depend>
  <!-- The nav_core adapter: only where the navigation stack exists (ROS Noetic/Melodic robots);
       Debian's ROS 1 (ROS_DISTRO=Debian) has no nav_core or costmap_2d. -->
  <depend condition="$ROS_DISTRO != Debian">nav_core</depend>
  <depend condition="$ROS_DISTRO != Debian">costmap_2d</depend>
  <depend condition="$ROS_DISTRO != Debian">pluginlib</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>

  <export>
    <nav_core plugin="${prefix}/nav_core_plugins.xml"/>
  </export>
  <test_depend>actionlib_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
</package>
