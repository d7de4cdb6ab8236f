// nav_core::BaseLocalPlanner adapter (type string "dwa_social/DWASocialPlannerROS") for move_base on
// ROS distributions with the navigation stack. Thin by design: it reads costmap_2d's char map in place
// through a social_layer::core::GridView (no copy), converts the plan/pose/footprint and calls the same
// dwa_social::core::Planner as the navigator; parameters are the navigator's DWASocialPlannerROS keys.
// Built only when nav_core and costmap_2d are found (never on Debian).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <costmap_2d/costmap_2d_ros.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_core/base_local_planner.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include "dwa_social/DWASocialConfig.h"
#include "dwa_social/core/planner.h"

namespace dwa_social
{
class DWASocialPlannerROS : public nav_core::BaseLocalPlanner
{
public:
  DWASocialPlannerROS() = default;
  ~DWASocialPlannerROS() override = default;

  void initialize(std::string name, tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros) override;
  bool setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) override;
  bool computeVelocityCommands(geometry_msgs::Twist& cmd_vel) override;
  bool isGoalReached() override;

private:
  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void reconfigure(dwa_social::DWASocialConfig& config, uint32_t level);

  bool initialized_ = false;
  std::string name_;
  tf2_ros::Buffer* tf_ = nullptr;
  costmap_2d::Costmap2DROS* costmap_ros_ = nullptr;
  std::unique_ptr<core::Planner> planner_;
  std::mutex mutex_;  // planner_ vs dynamic_reconfigure; odom state
  std::vector<geometry_msgs::PoseStamped> plan_;  // as given by move_base (global frame)
  bool goal_reached_ = false;
  double odom_v_ = 0.0, odom_w_ = 0.0, odom_timeout_ = 0.5;
  ros::Time odom_stamp_;
  ros::Subscriber odom_sub_;
  ros::Publisher local_plan_pub_, candidates_pub_, scores_pub_;
  std::unique_ptr<dynamic_reconfigure::Server<dwa_social::DWASocialConfig>> reconfigure_;
};

}  // namespace dwa_social
