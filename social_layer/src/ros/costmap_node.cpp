// costmap_node: one layered costmap from the private namespace, like costmap_2d_node.
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include "social_layer/ros/costmap_host.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "costmap_node");
  ros::NodeHandle pnh("~");
  tf2_ros::Buffer tf(ros::Duration(10.0));
  tf2_ros::TransformListener listener(tf);
  std::unique_ptr<social_layer::CostmapHost> host;
  try
  {
    host = std::make_unique<social_layer::CostmapHost>("costmap_node", pnh, tf);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("costmap_node: %s", e.what());
    return 1;
  }
  host->start();
  ros::spin();
  return 0;
}
