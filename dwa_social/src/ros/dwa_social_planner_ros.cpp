// nav_core adapter (see dwa_social/ros/dwa_social_planner_ros.h). Only what nav_core/costmap_2d force on
// it lives here; parameters, people, plan transform, reconfigure and the grid view are the shared glue.
#include "dwa_social/ros/dwa_social_planner_ros.h"

#include <cmath>

#include <costmap_2d/inflation_layer.h>
#include <nav_msgs/Path.h>
#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/Float64MultiArray.h>
#include <visualization_msgs/MarkerArray.h>

#include "dwa_social/ros/parameters.h"
#include "dwa_social/ros/plan_transform.h"
#include "dwa_social/ros/visualization.h"
#include "social_layer/core/footprint.h"
#include "social_layer/ros/costmap_2d_grid_view.h"
#include "social_layer/ros/parameters.h"

PLUGINLIB_EXPORT_CLASS(dwa_social::DWASocialPlannerROS, nav_core::BaseLocalPlanner)

namespace dwa_social
{
namespace
{
// The local costmap's inflation (the first enabled costmap_2d::InflationLayer): its parameters from the
// layer's namespace (costmap_2d has no getters for them), the inscribed radius from the layered
// costmap. No inflation layer: an invalid model (every cost below 253 under the footprint is social).
core::InflationModel inflationModel(costmap_2d::Costmap2DROS* costmap_ros)
{
  core::InflationModel model;
  costmap_2d::LayeredCostmap* layered = costmap_ros->getLayeredCostmap();
  for (const boost::shared_ptr<costmap_2d::Layer>& layer : *layered->getPlugins())
  {
    if (!boost::dynamic_pointer_cast<costmap_2d::InflationLayer>(layer))
      continue;
    ros::NodeHandle nh("~/" + layer->getName());
    bool enabled = true;
    nh.param("enabled", enabled, enabled);
    if (!enabled)
      continue;
    model.inscribed_radius = layered->getInscribedRadius();
    model.inflation_radius = 0.55;  // costmap_2d's defaults
    model.cost_scaling_factor = 10.0;
    nh.param("inflation_radius", model.inflation_radius, model.inflation_radius);
    nh.param("cost_scaling_factor", model.cost_scaling_factor, model.cost_scaling_factor);
    return model;
  }
  return model;
}
}  // namespace

void DWASocialPlannerROS::initialize(std::string name, tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros)
{
  if (initialized_)
  {
    ROS_WARN("%s: already initialised", name.c_str());
    return;
  }
  name_ = name;
  tf_ = tf;
  costmap_ros_ = costmap_ros;
  people_problems_ = std::make_unique<social_layer::PeopleProblems>(name);
  ros::NodeHandle pnh("~/" + name), parent("~");
  // move_base's controller_frequency sets the control period of the dynamic window, as for
  // base_local_planner.
  double controller_frequency = 10.0;
  parent.param("controller_frequency", controller_frequency, controller_frequency);
  std::string odom_topic, people_topic;
  try
  {
    namespace sp = social_layer::params;
    odom_timeout_ = sp::getDouble(pnh, "odom_timeout", odom_timeout_);
    odom_topic = sp::getTopic(pnh, "odom_topic", "odom");
    people_topic = sp::getTopic(pnh, "people_topic", "people");
    people_timeout_ = sp::getDouble(pnh, "people_timeout", people_timeout_);
    if (!(odom_timeout_ > 0.0) || !(people_timeout_ > 0.0))
      throw std::invalid_argument("parameters " + pnh.getNamespace() + "/odom_timeout and people_timeout must be > 0 (s)");
    core::PlannerParams params = ros_glue::loadPlannerParams(
        pnh, 1.0 / controller_frequency, { "odom_topic", "odom_timeout", "people_topic", "people_timeout" });
    // The people prediction's personal space: the local costmap's social layer (costmap_2d adapter);
    // move_base names its local costmap "local_costmap".
    params.prediction.personal_space = ros_glue::costmapPersonalSpace(
        ros::NodeHandle("~/local_costmap"), "social_layer::Costmap2DSocialLayer", name);
    planner_ = std::make_unique<core::Planner>(params);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_FATAL("%s: %s", name.c_str(), e.what());
    throw;
  }
  // Read once: a dynamic_reconfigure of the inflation layer later does not reach the social cost.
  planner_->setInflation(inflationModel(costmap_ros_));
  local_plan_pub_ = pnh.advertise<nav_msgs::Path>("local_plan", 1);
  candidates_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("candidate_trajectories", 1);
  scores_pub_ = pnh.advertise<std_msgs::Float64MultiArray>("critic_scores", 1);
  runner_up_pub_ = pnh.advertise<std_msgs::Float64MultiArray>("critic_scores_runner_up", 1);
  odom_sub_ = ros::NodeHandle().subscribe(odom_topic, 10, &DWASocialPlannerROS::odomCallback, this);
  people_sub_ = ros::NodeHandle().subscribe(people_topic, 5, &DWASocialPlannerROS::peopleCallback, this);
  reconfigure_ = std::make_unique<ros_glue::PlannerReconfigure>(pnh, *planner_, mutex_, name);
  initialized_ = true;
}

void DWASocialPlannerROS::odomCallback(const nav_msgs::Odometry::ConstPtr& msg)
{
  const double v = msg->twist.twist.linear.x, w = msg->twist.twist.angular.z;
  if (!std::isfinite(v) || !std::isfinite(w))
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  odom_v_ = v;
  odom_w_ = w;
  odom_stamp_ = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
}

void DWASocialPlannerROS::peopleCallback(const human_tracker::People::ConstPtr& msg)
{
  const std::string frame = costmap_ros_->getGlobalFrameID();
  const social_layer::PeopleInFrame in = social_layer::peopleInFrame(*tf_, *msg, frame, ros::Time::now());
  people_problems_->report(in, frame);
  if (!in.ok())
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  people_.set(in.people, in.stamp.toSec(), ros::Time::now().toSec());
}

bool DWASocialPlannerROS::setPlan(const std::vector<geometry_msgs::PoseStamped>& plan)
{
  if (!initialized_ || plan.empty())
    return false;
  const bool new_goal = plan_.empty() || std::hypot(plan.back().pose.position.x - plan_.back().pose.position.x,
                                                    plan.back().pose.position.y - plan_.back().pose.position.y) > 1e-3;
  plan_ = plan;
  if (new_goal)
    goal_reached_ = false;
  std::lock_guard<std::mutex> lock(mutex_);
  if (new_goal)
    planner_->clearGoal();  // set again in the local frame by the next computeVelocityCommands
  return true;
}

bool DWASocialPlannerROS::computeVelocityCommands(geometry_msgs::Twist& cmd_vel)
{
  cmd_vel = geometry_msgs::Twist();
  if (!initialized_ || plan_.empty())
    return false;
  geometry_msgs::PoseStamped robot;
  if (!costmap_ros_->getRobotPose(robot))
  {
    ROS_WARN_THROTTLE(1.0, "%s: no robot pose", name_.c_str());
    return false;
  }
  // plan and goal into the local costmap frame (latest transform)
  const std::string frame = costmap_ros_->getGlobalFrameID();
  core::Path2 path;
  core::Pose2 goal;
  std::string reason;
  if (!ros_glue::planInFrame(*tf_, frame, plan_.front().header.frame_id, ros_glue::toPath2(plan_),
                             ros_glue::toPose2(plan_.back().pose), ros::Duration(0.1), path, goal, reason))
  {
    ROS_WARN_THROTTLE(1.0, "%s: cannot transform the plan: %s", name_.c_str(), reason.c_str());
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time now = ros::Time::now();
  if ((now - odom_stamp_).toSec() > odom_timeout_)
  {
    ROS_WARN_THROTTLE(1.0, "%s: odom is stale (odom_timeout %.2f s): zero command", name_.c_str(), odom_timeout_);
    return false;
  }
  if (!planner_->hasGoal())
    planner_->setGoal(goal);
  else
    planner_->moveGoal(goal);
  planner_->setPlan(path);
  planner_->setPeople(people_.at(now.toSec(), people_timeout_));
  // footprint from costmap_2d (padded already)
  std::vector<social_layer::core::Point2> polygon;
  for (const auto& p : costmap_ros_->getRobotFootprint())
    polygon.push_back(social_layer::core::Point2{ p.x, p.y });
  core::PlanResult r;
  {
    costmap_2d::Costmap2D* costmap = costmap_ros_->getCostmap();
    boost::unique_lock<costmap_2d::Costmap2D::mutex_t> costmap_lock(*costmap->getMutex());
    if (polygon.size() >= 3)
      planner_->setFootprint(social_layer::core::makeFootprint(polygon));
    r = planner_->computeVelocityCommands(ros_glue::toPose2(robot.pose), odom_v_, odom_w_,
                                          social_layer::gridViewOf(*costmap));  // char map read in place
  }
  std_msgs::Header header;
  header.frame_id = frame;
  header.stamp = ros::Time::now();
  if (r.best >= 0)
    local_plan_pub_.publish(ros_glue::toPath(planner_->candidates()[static_cast<std::size_t>(r.best)], header));
  if (candidates_pub_.getNumSubscribers() > 0)
    candidates_pub_.publish(ros_glue::candidateMarkers(*planner_, header));
  scores_pub_.publish(ros_glue::criticScores(*planner_, r));
  if (runner_up_pub_.getNumSubscribers() > 0)
    runner_up_pub_.publish(ros_glue::runnerUpScores(*planner_, r));
  // the stall relaxation's scale changed, a back-up out of a corner began / was refused
  for (const std::string& note : planner_->takeLogNotes())
    ROS_INFO("%s: %s", name_.c_str(), note.c_str());
  switch (r.status)
  {
    case core::PlanStatus::kGoalReached:
      goal_reached_ = true;
      return true;
    case core::PlanStatus::kFollowing:
    case core::PlanStatus::kRotatingToGoal:
      cmd_vel.linear.x = r.v;
      cmd_vel.angular.z = r.w;
      return true;
    case core::PlanStatus::kWaitingForPeople:
      // A valid (zero) command: move_base must not start its recovery behaviours while a person passes.
      ROS_INFO_THROTTLE(2.0, "%s: %s", name_.c_str(), r.reason.c_str());
      return true;
    case core::PlanStatus::kNoAdmissibleTrajectory:
    case core::PlanStatus::kInvalidInput:
      ROS_WARN_THROTTLE(1.0, "%s: %s: %s", name_.c_str(), core::toString(r.status), r.reason.c_str());
      return false;
  }
  return false;
}

bool DWASocialPlannerROS::isGoalReached()
{
  return initialized_ && goal_reached_;
}

}  // namespace dwa_social
