// nav_core::BaseLocalPlanner adapter (type string "dwa_social/DWASocialPlannerROS") for move_base on
// ROS distributions with the navigation stack. Thin by design: it reads costmap_2d's char map in place
// (social_layer::gridViewOf, no copy), converts the plan/pose/footprint (plan_transform.h), subscribes
// `people_topic` (human_tracker/People, social_layer::peopleInFrame into the local costmap frame, aged
// by core::PeopleTrack, dropped after people_timeout) and calls the same dwa_social::core::Planner as the
// navigator; parameters are the navigator's DWASocialPlannerROS keys (+ odom_topic, odom_timeout,
// people_topic, people_timeout), dynamic_reconfigure is ros_glue::PlannerReconfigure.
// Built only when nav_core and costmap_2d are found (never on Debian).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <costmap_2d/costmap_2d_ros.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <human_tracker/People.h>
#include <nav_core/base_local_planner.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include "dwa_social/core/people_track.h"
#include "dwa_social/core/planner.h"
#include "dwa_social/ros/planner_reconfigure.h"
#include "social_layer/ros/people_conversion.h"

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
  void peopleCallback(const human_tracker::People::ConstPtr& msg);

  bool initialized_ = false;
  std::string name_;
  tf2_ros::Buffer* tf_ = nullptr;
  costmap_2d::Costmap2DROS* costmap_ros_ = nullptr;
  std::unique_ptr<core::Planner> planner_;
  std::mutex mutex_;  // planner_ vs dynamic_reconfigure; odom and people state
  std::vector<geometry_msgs::PoseStamped> plan_;  // as given by move_base (global frame)
  bool goal_reached_ = false;
  double odom_v_ = 0.0, odom_w_ = 0.0, odom_timeout_ = 0.5;
  ros::Time odom_stamp_;
  core::PeopleTrack people_;  // local costmap frame
  double people_timeout_ = 1.0;  // s, people older than this are not predicted (the navigator's key)
  std::unique_ptr<social_layer::PeopleProblems> people_problems_;
  ros::Subscriber odom_sub_, people_sub_;
  ros::Publisher local_plan_pub_, candidates_pub_, scores_pub_, runner_up_pub_;
  std::unique_ptr<ros_glue::PlannerReconfigure> reconfigure_;
};

}  // namespace dwa_social
