// navigator: Debian's stand-in for move_base (see dwa_social/ros/navigator.h).
#include <stdexcept>

#include <ros/ros.h>

#include "dwa_social/ros/navigator.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "navigator");
  ros::NodeHandle nh, pnh("~");
  try
  {
    dwa_social::Navigator navigator(nh, pnh);
    ros::AsyncSpinner spinner(3);
    spinner.start();
    ros::waitForShutdown();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("navigator: %s", e.what());
    return 1;
  }
  return 0;
}
