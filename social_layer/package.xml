<?xml version="1.0"?>
<package format="3">
  <name>social_layer</name>
  <version>0.1.0</version>
  <description>
    Layered costmap host with costmap_2d's contract (static, obstacle, inflation layers) and the
    personal-space social layer (Kirby's asymmetric Gaussian). ROS-free core library + thin ROS glue:
    costmap_node, pluginlib layers (base social_layer::Layer), and a costmap_2d::Layer adapter built
    when costmap_2d is found.
  </description>
  <maintainer email="dev@social-nav.invalid">Social navigation team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>pluginlib</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>map_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>human_tracker</depend>
  <!-- The costmap_2d adapter: only where the navigation stack exists (ROS Noetic/Melodic robots);
       Debian's ROS 1 (ROS_DISTRO=Debian) has no costmap_2d. -->
  <depend condition="$ROS_DISTRO != Debian">costmap_2d</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>rospy</test_depend>

  <export>
    <social_layer plugin="${prefix}/layer_plugins.xml"/>
    <costmap_2d plugin="${prefix}/costmap_2d_plugins.xml"/>
  </export>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>tf2_msgs</test_depend>
</package>
