#include "dwa_social/ros/navigator.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Float64MultiArray.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <visualization_msgs/MarkerArray.h>

#include "dwa_social/core/goal_blockage.h"
#include "dwa_social/ros/visualization.h"
#include "social_layer/core/inflation_layer.h"
#include "social_layer/ros/people_conversion.h"

namespace dwa_social
{
namespace
{
core::Pose2 toPose2(const geometry_msgs::PoseStamped& p)
{
  return core::Pose2{ p.pose.position.x, p.pose.position.y, tf2::getYaw(p.pose.orientation) };
}

bool finiteQuaternion(const geometry_msgs::Quaternion& q)
{
  const double n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  return std::isfinite(n) && std::fabs(n - 1.0) < 1e-2;
}

// The personal-space model of the prediction: the local costmap's social layer parameters (its plugin
// of type social_layer::SocialLayer, the same YAML keys), or the model's defaults when it has none.
social_layer::core::PersonalSpaceParams predictionPersonalSpace(const ros::NodeHandle& local_costmap_nh)
{
  XmlRpc::XmlRpcValue plugins;
  if (local_costmap_nh.getParam("plugins", plugins) && plugins.getType() == XmlRpc::XmlRpcValue::TypeArray)
    for (int i = 0; i < plugins.size(); ++i)
    {
      XmlRpc::XmlRpcValue& pl = plugins[i];
      if (pl.getType() == XmlRpc::XmlRpcValue::TypeStruct && pl.hasMember("type") && pl.hasMember("name") &&
          pl["type"].getType() == XmlRpc::XmlRpcValue::TypeString &&
          pl["name"].getType() == XmlRpc::XmlRpcValue::TypeString &&
          static_cast<std::string>(pl["type"]) == "social_layer::SocialLayer")
      {
        const ros::NodeHandle layer_nh(local_costmap_nh, static_cast<std::string>(pl["name"]));
        ROS_INFO("navigator: people prediction uses the personal-space parameters of '%s'",
                 layer_nh.getNamespace().c_str());
        return social_layer::loadSocialLayerParams(layer_nh).personal_space;
      }
    }
  ROS_WARN("navigator: the local costmap has no social_layer::SocialLayer; the people prediction uses the default "
           "personal-space parameters");
  return social_layer::core::PersonalSpaceParams{};
}

// A planar pose through a (planar) transform: the global -> local costmap frame change.
core::Pose2 transformPose(const geometry_msgs::TransformStamped& t, const core::Pose2& p)
{
  const double yaw = tf2::getYaw(t.transform.rotation), c = std::cos(yaw), s = std::sin(yaw);
  return core::Pose2{ t.transform.translation.x + c * p.x - s * p.y, t.transform.translation.y + s * p.x + c * p.y,
                      p.theta + yaw };
}

// The local costmap's inflation for the social cost (the first enabled social_layer InflationLayer;
// none: an invalid model). Read every cycle, so dynamic_reconfigure of the layer is followed.
core::InflationModel inflationModel(const social_layer::core::LayeredCostmap& costmap)
{
  core::InflationModel model;
  for (const auto& layer : costmap.layers())
  {
    const auto inflation = std::dynamic_pointer_cast<social_layer::core::InflationLayer>(layer);
    if (!inflation || !inflation->enabled())
      continue;
    const social_layer::core::InflationLayerParams p = inflation->params();
    model.inscribed_radius = costmap.footprint().inscribed_radius;
    model.inflation_radius = p.inflation_radius;
    model.cost_scaling_factor = p.cost_scaling_factor;
    break;
  }
  return model;
}
}  // namespace

Navigator::Navigator(ros::NodeHandle nh, ros::NodeHandle private_nh)
  : nh_(nh), pnh_(private_nh), tf_(ros::Duration(10.0)), tf_listener_(tf_)
{
  params_ = ros_glue::loadNavigatorParams(pnh_);
  replan_policy_.hysteresis = params_.replan_hysteresis;
  const double period = 1.0 / params_.controller_frequency;
  core::PlannerParams planner_params = ros_glue::loadPlannerParams(ros::NodeHandle(pnh_, "DWASocialPlannerROS"), period);
  planner_params.prediction.personal_space = predictionPersonalSpace(ros::NodeHandle(pnh_, "local_costmap"));
  planner_ = std::make_unique<core::Planner>(planner_params);
  global_planner_ =
      std::make_unique<core::GlobalPlanner>(ros_glue::loadGlobalPlannerParams(ros::NodeHandle(pnh_, "global_planner")));
  global_costmap_ = std::make_unique<social_layer::CostmapHost>("global_costmap", ros::NodeHandle(pnh_, "global_costmap"), tf_);
  local_costmap_ = std::make_unique<social_layer::CostmapHost>("local_costmap", ros::NodeHandle(pnh_, "local_costmap"), tf_);
  planner_->setFootprint(local_costmap_->layeredCostmap().footprint());

  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  global_plan_pub_ = pnh_.advertise<nav_msgs::Path>("global_plan", 1, true);
  local_plan_pub_ = pnh_.advertise<nav_msgs::Path>("local_plan", 1);
  candidates_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("candidate_trajectories", 1);
  scores_pub_ = pnh_.advertise<std_msgs::Float64MultiArray>("critic_scores", 1);
  cycle_time_pub_ = pnh_.advertise<std_msgs::Float64>("cycle_time", 10);
  cmd_latency_pub_ = pnh_.advertise<std_msgs::Float64>("cmd_latency", 10);
  action_goal_pub_ = nh_.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
  odom_sub_ = nh_.subscribe("odom", 10, &Navigator::odomCallback, this);
  scan_sub_ = nh_.subscribe("scan", 10, &Navigator::scanCallback, this);
  simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &Navigator::simpleGoal, this);
  people_sub_ = nh_.subscribe(params_.people_topic, 5, &Navigator::peopleCallback, this);

  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<dwa_social::DWASocialConfig>>(
      ros::NodeHandle(pnh_, "DWASocialPlannerROS"));
  reconfigure_->setCallback([this](dwa_social::DWASocialConfig& c, uint32_t level) { reconfigure(c, level); });

  global_costmap_->start();
  local_costmap_->start();
  server_ = std::make_unique<ActionServer>(nh_, "move_base",
                                           [this](const move_base_msgs::MoveBaseGoalConstPtr& g) { execute(g); }, false);
  server_->start();
  ROS_INFO("navigator: ready (global costmap in '%s', local costmap in '%s', %.1f Hz control)",
           global_costmap_->globalFrame().c_str(), local_costmap_->globalFrame().c_str(), params_.controller_frequency);
}

Navigator::~Navigator()
{
  if (server_)
    server_->shutdown();
  if (global_costmap_)
    global_costmap_->stop();
  if (local_costmap_)
    local_costmap_->stop();
}

void Navigator::reconfigure(dwa_social::DWASocialConfig& c, uint32_t)
{
  std::lock_guard<std::mutex> lock(planner_mutex_);
  core::PlannerParams p = planner_->params();
  p = ros_glue::applyReconfigure(p, c);
  try
  {
    planner_->setParams(p);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_ERROR("navigator: dynamic_reconfigure refused, keeping the previous parameters: %s", e.what());
  }
}

void Navigator::odomCallback(const nav_msgs::Odometry::ConstPtr& msg)
{
  const double v = msg->twist.twist.linear.x, w = msg->twist.twist.angular.z;
  if (!std::isfinite(v) || !std::isfinite(w))
  {
    ROS_WARN_THROTTLE(2.0, "navigator: odom with non-finite velocity ignored (the watchdog will stop the robot)");
    return;
  }
  std::lock_guard<std::mutex> lock(state_mutex_);
  odom_v_ = v;
  odom_w_ = w;
  odom_stamp_ = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
  have_odom_ = true;
}

void Navigator::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(state_mutex_);
  scan_stamp_ = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
  have_scan_ = true;
}

void Navigator::peopleCallback(const human_tracker::People::ConstPtr& msg)
{
  const std::string& local_frame = local_costmap_->globalFrame();
  const ros::Time stamp = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
  const std::string frame = msg->header.frame_id.empty() ? local_frame : msg->header.frame_id;
  geometry_msgs::TransformStamped t;
  try
  {
    t = tf_.lookupTransform(local_frame, frame, stamp, ros::Duration(0.05));
  }
  catch (const tf2::TransformException& e)
  {
    try
    {
      t = tf_.lookupTransform(local_frame, frame, ros::Time(0));
      ROS_WARN_THROTTLE(2.0, "navigator: people: no transform '%s' -> '%s' at the message stamp (%s); using the latest",
                        frame.c_str(), local_frame.c_str(), e.what());
    }
    catch (const tf2::TransformException& e2)
    {
      ROS_WARN_THROTTLE(2.0, "navigator: people ignored, no transform '%s' -> '%s': %s", frame.c_str(),
                        local_frame.c_str(), e2.what());
      return;
    }
  }
  std::vector<social_layer::core::PersonState> people = social_layer::toPersonStates(*msg, t);
  std::lock_guard<std::mutex> lock(state_mutex_);
  people_ = std::move(people);
  people_stamp_ = stamp;
  people_received_ = ros::Time::now();
  have_people_ = true;
}

std::vector<core::PredictedPerson> Navigator::peopleAt(const ros::Time& now) const
{
  std::vector<core::PredictedPerson> out;
  std::lock_guard<std::mutex> lock(state_mutex_);
  if (people_.empty())
    return out;
  const double age = (now - people_stamp_).toSec();
  if (age > params_.people_timeout || age < -params_.people_timeout)
  {
    ROS_WARN_THROTTLE(5.0, "navigator: people are %.2f s old (people_timeout %.2f s), not predicted", age,
                      params_.people_timeout);
    return out;
  }
  out.reserve(people_.size());
  for (const auto& p : people_)
    out.push_back(core::PredictedPerson{ p, age });
  return out;
}

void Navigator::simpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg)
{
  // As move_base: re-publish as an action goal so rviz's 2D Nav Goal goes through the action server.
  move_base_msgs::MoveBaseActionGoal action_goal;
  action_goal.header.stamp = ros::Time::now();
  action_goal.goal.target_pose = *msg;
  action_goal_pub_.publish(action_goal);
}

std::string Navigator::staleReason(const ros::Time& now) const
{
  std::lock_guard<std::mutex> lock(state_mutex_);
  char buf[256];
  if (!have_odom_)
    return "no odom received on '" + odom_sub_.getTopic() + "'";
  const double odom_age = (now - odom_stamp_).toSec();
  if (odom_age > params_.odom_timeout || odom_age < -params_.odom_timeout)
  {
    std::snprintf(buf, sizeof(buf), "odom is %.2f s old (odom_timeout %.2f s)", odom_age, params_.odom_timeout);
    return buf;
  }
  if (params_.scan_timeout > 0.0)
  {
    if (!have_scan_)
      return "no scan received on '" + scan_sub_.getTopic() + "'";
    const double scan_age = (now - scan_stamp_).toSec();
    if (scan_age > params_.scan_timeout || scan_age < -params_.scan_timeout)
    {
      std::snprintf(buf, sizeof(buf), "scan is %.2f s old (scan_timeout %.2f s)", scan_age, params_.scan_timeout);
      return buf;
    }
  }
  // People: once the tracker has been heard from, its silence means the robot would drive blind to people.
  if (params_.people_watchdog_timeout > 0.0 && have_people_)
  {
    const double silent = (now - people_received_).toSec();
    if (silent > params_.people_watchdog_timeout || silent < -params_.people_watchdog_timeout)
    {
      std::snprintf(buf, sizeof(buf), "no people on '%s' for %.2f s (people_watchdog_timeout %.2f s)",
                    people_sub_.getTopic().c_str(), silent, params_.people_watchdog_timeout);
      return buf;
    }
  }
  if (local_costmap_->lastUpdateTime() <= 0.0)
    return "local costmap not updated yet (waiting for TF / the first update)";
  const double costmap_age = now.toSec() - local_costmap_->lastUpdateTime();
  if (costmap_age > params_.costmap_timeout)
  {
    std::snprintf(buf, sizeof(buf), "local costmap is %.2f s old (costmap_timeout %.2f s)", costmap_age,
                  params_.costmap_timeout);
    return buf;
  }
  if (!local_costmap_->isCurrent())
    return "local costmap is not current: " + local_costmap_->staleReason();
  return "";
}

bool Navigator::toGlobalFrame(const geometry_msgs::PoseStamped& in, geometry_msgs::PoseStamped& out,
                              std::string& reason)
{
  if (!std::isfinite(in.pose.position.x) || !std::isfinite(in.pose.position.y) || !finiteQuaternion(in.pose.orientation))
  {
    reason = "goal pose is not finite or its quaternion is not normalised";
    return false;
  }
  geometry_msgs::PoseStamped stamped = in;
  if (stamped.header.frame_id.empty())
  {
    // Documented behaviour (dwa_social/README.md): an empty frame_id means the global costmap's frame.
    ROS_WARN("navigator: the goal has an empty frame_id; interpreting it in the global costmap frame '%s'",
             global_costmap_->globalFrame().c_str());
    stamped.header.frame_id = global_costmap_->globalFrame();
  }
  stamped.header.stamp = ros::Time(0);  // latest transform: goals are given once and meant "now"
  try
  {
    out = tf_.transform(stamped, global_costmap_->globalFrame(), ros::Duration(0.5));
    return true;
  }
  catch (const tf2::TransformException& e)
  {
    reason = std::string("cannot transform the goal into '") + global_costmap_->globalFrame() + "': " + e.what();
    return false;
  }
}

bool Navigator::planGlobal(std::string& reason)
{
  geometry_msgs::PoseStamped robot;
  if (!global_costmap_->getRobotPose(robot))
  {
    reason = "no robot pose in the global costmap frame";
    return false;
  }
  core::GlobalPlan plan;
  double current_cost = std::numeric_limits<double>::quiet_NaN();  // no followed plan
  const double rx = robot.pose.position.x, ry = robot.pose.position.y;
  {
    std::lock_guard<std::mutex> lock(global_costmap_->mutex());
    const auto view = global_costmap_->layeredCostmap().costmap().view();
    plan = global_planner_->makePlan(view, rx, ry, goal_global_.pose.position.x, goal_global_.pose.position.y);
    if (plan.ok && !global_path_.empty())
    {
      // The followed plan's remaining cost on this very costmap (from the vertex nearest the robot).
      const std::size_t from = core::nearestVertex(global_path_, rx, ry);
      current_cost = global_planner_->pathCost(view, global_path_, from) +
                     std::hypot(global_path_[from].x - rx, global_path_[from].y - ry);
    }
  }
  if (!plan.ok)
  {
    reason = plan.reason;
    return false;
  }
  // No plan from the robot can cost less than the straight line to the goal (a free step costs its length).
  const double lower_bound = std::hypot(goal_global_.pose.position.x - rx, goal_global_.pose.position.y - ry);
  if (!replan_policy_.adoptNew(current_cost, plan.cost, lower_bound))
    return true;  // keep following the current plan (hysteresis: no swinging between near-equal routes)
  global_path_ = plan.path;
  std_msgs::Header header;
  header.frame_id = global_costmap_->globalFrame();
  header.stamp = ros::Time::now();
  global_plan_pub_.publish(ros_glue::toPath(global_path_, header));
  return true;
}

bool Navigator::goalBlockedByPerson(std::string& who)
{
  if (params_.blocked_goal_radius <= 0.0)
    return false;
  const std::vector<core::PredictedPerson> people = peopleAt(ros::Time::now());
  if (people.empty())
    return false;
  geometry_msgs::TransformStamped g2l;
  try
  {
    g2l = tf_.lookupTransform(local_costmap_->globalFrame(), global_costmap_->globalFrame(), ros::Time(0));
  }
  catch (const tf2::TransformException&)
  {
    return false;
  }
  const core::Pose2 goal_local = transformPose(g2l, toPose2(goal_global_));
  const int k = core::personOnGoal(goal_local, people, params_.blocked_goal_radius);
  if (k < 0)
    return false;
  const auto& p = people[static_cast<std::size_t>(k)].state;
  char text[160];
  std::snprintf(text, sizeof(text), "a person at %.2f m from the goal (blocked_goal_radius %.2f m)",
                std::hypot(p.x - goal_local.x, p.y - goal_local.y), params_.blocked_goal_radius);
  who = text;
  return true;
}

bool Navigator::routeBlockedByPeople(std::string& who)
{
  const std::size_t n = peopleAt(ros::Time::now()).size();
  if (n == 0)
    return false;
  who = std::to_string(n) + (n == 1 ? " person" : " people") + " tracked (their bodies may close the route)";
  return true;
}

bool Navigator::globalPlanBlocked()
{
  geometry_msgs::PoseStamped robot;
  if (global_path_.empty() || !global_costmap_->getRobotPose(robot))
    return false;
  const std::size_t from = core::nearestVertex(global_path_, robot.pose.position.x, robot.pose.position.y);
  std::lock_guard<std::mutex> lock(global_costmap_->mutex());
  return global_planner_->isBlocked(global_costmap_->layeredCostmap().costmap().view(), global_path_, from);
}

void Navigator::publishCommand(double v, double w)
{
  geometry_msgs::Twist cmd;
  cmd.linear.x = v;
  cmd.angular.z = w;
  cmd_pub_.publish(cmd);
}

void Navigator::publishZero()
{
  publishCommand(0.0, 0.0);
}

void Navigator::publishCommandLatency()
{
  if (command_observation_stamp_ <= 0.0)
    return;  // no scan in the local costmap (no obstacle layer, or none received yet)
  std_msgs::Float64 msg;
  msg.data = ros::Time::now().toSec() - command_observation_stamp_;  // ROS time: simulated under use_sim_time
  cmd_latency_pub_.publish(msg);
}

core::PlanResult Navigator::controlOnce(bool first_cycle)
{
  // Wall-clock duration of the cycle on ~cycle_time (s); a cycle longer than the control period is a
  // deadline miss (counted, throttled warning).
  struct CycleTimer
  {
    Navigator& nav;
    std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
    ~CycleTimer()
    {
      std_msgs::Float64 msg;
      msg.data = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      nav.cycle_time_pub_.publish(msg);
      if (msg.data > 1.0 / nav.params_.controller_frequency)
      {
        ++nav.deadline_misses_;
        ROS_WARN_THROTTLE(10.0, "navigator: control cycle took %.1f ms > period %.1f ms (%lu misses so far)",
                          1e3 * msg.data, 1e3 / nav.params_.controller_frequency, nav.deadline_misses_);
      }
    }
  } timer{ *this };
  core::PlanResult result;
  result.status = core::PlanStatus::kInvalidInput;
  command_observation_stamp_ = -1.0;
  geometry_msgs::PoseStamped robot;
  if (!local_costmap_->getRobotPose(robot))
  {
    result.reason = "no robot pose in the local costmap frame";
    return result;
  }
  // The global plan and goal as seen in the local costmap's frame now.
  const std::string& local_frame = local_costmap_->globalFrame();
  geometry_msgs::TransformStamped g2l;
  try
  {
    g2l = tf_.lookupTransform(local_frame, global_costmap_->globalFrame(), ros::Time(0));
  }
  catch (const tf2::TransformException& e)
  {
    result.reason = std::string("no transform from the global to the local costmap frame: ") + e.what();
    return result;
  }
  core::Path2 local_path;
  local_path.reserve(global_path_.size());
  for (const auto& p : global_path_)
  {
    const core::Pose2 q = transformPose(g2l, core::Pose2{ p.x, p.y, 0.0 });
    local_path.push_back(social_layer::core::Point2{ q.x, q.y });
  }
  const core::Pose2 goal_local = transformPose(g2l, toPose2(goal_global_));
  double v, w;
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    v = odom_v_;
    w = odom_w_;
  }
  const std::vector<core::PredictedPerson> people = peopleAt(ros::Time::now());
  std::lock_guard<std::mutex> planner_lock(planner_mutex_);
  const core::PeopleInput people_in = planner_->setPeople(people);
  // No relaxing of personal spaces to reach a goal a person stands on: that is a wait, not a stall.
  planner_->allowStallRelaxation(params_.blocked_goal_radius <= 0.0 ||
                                 core::personOnGoal(goal_local, people, params_.blocked_goal_radius) < 0);
  if (people_in.skipped_non_finite > 0)
    ROS_WARN_THROTTLE(2.0, "navigator: %zu people with non-finite position or velocity not predicted",
                      people_in.skipped_non_finite);
  if (first_cycle)
    planner_->setGoal(goal_local);
  else
    planner_->moveGoal(goal_local);
  planner_->setPlan(local_path);
  {
    std::lock_guard<std::mutex> lock(local_costmap_->mutex());
    planner_->setFootprint(local_costmap_->layeredCostmap().footprint());
    planner_->setInflation(inflationModel(local_costmap_->layeredCostmap()));
    // the scans in this grid (set with it under the same lock)
    command_observation_stamp_ = local_costmap_->newestObservationStamp();
    result = planner_->computeVelocityCommands(toPose2(robot), v, w, local_costmap_->layeredCostmap().costmap().view());
  }
  std_msgs::Header header;
  header.frame_id = local_frame;
  header.stamp = ros::Time::now();
  if (result.best >= 0)
    local_plan_pub_.publish(ros_glue::toPath(planner_->candidates()[static_cast<std::size_t>(result.best)], header));
  if (params_.publish_candidates && candidates_pub_.getNumSubscribers() > 0)
    candidates_pub_.publish(ros_glue::candidateMarkers(*planner_, header));
  scores_pub_.publish(ros_glue::criticScores(*planner_, result));
  return result;
}

void Navigator::execute(const move_base_msgs::MoveBaseGoalConstPtr& goal_msg)
{
  std::string reason;
  if (!toGlobalFrame(goal_msg->target_pose, goal_global_, reason))
  {
    ROS_ERROR("navigator: goal refused: %s", reason.c_str());
    server_->setAborted(emptyResult(), reason);
    return;
  }
  ROS_INFO("navigator: new goal (%.2f, %.2f) in '%s'", goal_global_.pose.position.x, goal_global_.pose.position.y,
           goal_global_.header.frame_id.c_str());
  global_path_.clear();
  bool first_cycle = true;
  bool goal_blocked = false;  // the last planning failed while people block the goal or the route
  ros::Time people_wait_since;  // when that wait began
  ros::Time last_plan_ok = ros::Time::now(), last_plan_try, last_valid_cmd = ros::Time::now();
  ros::Rate rate(params_.controller_frequency);
  while (nh_.ok())
  {
    if (server_->isPreemptRequested())
    {
      if (server_->isNewGoalAvailable())
      {
        const auto next = server_->acceptNewGoal();
        if (!toGlobalFrame(next->target_pose, goal_global_, reason))
        {
          publishZero();
          ROS_ERROR("navigator: goal refused: %s", reason.c_str());
          server_->setAborted(emptyResult(), reason);
          return;
        }
        ROS_INFO("navigator: goal replaced by (%.2f, %.2f)", goal_global_.pose.position.x, goal_global_.pose.position.y);
        global_path_.clear();
        first_cycle = true;
        goal_blocked = false;
        last_plan_ok = last_valid_cmd = ros::Time::now();
      }
      else
      {
        publishZero();
        ROS_INFO("navigator: goal cancelled");
        server_->setPreempted();
        return;
      }
    }
    const ros::Time now = ros::Time::now();
    // Global plan: at planner_frequency, when missing, and when the route became blocked.
    const bool due = params_.planner_frequency > 0.0 && (now - last_plan_try).toSec() >= 1.0 / params_.planner_frequency;
    if (global_path_.empty() || due || globalPlanBlocked())
    {
      last_plan_try = now;
      std::string who;
      if (planGlobal(reason))
      {
        last_plan_ok = now;
        goal_blocked = false;
      }
      else if (goalBlockedByPerson(who) || routeBlockedByPeople(who))
      {
        // People on the goal or across the route (a person in a door) are no reason to give up nor
        // to drive at them: wait, replan at planner_frequency, abort only after people_blocked_patience.
        if (!goal_blocked)
        {
          ROS_INFO("navigator: no global plan (%s) with %s; waiting (up to people_blocked_patience %.0f s)",
                   reason.c_str(), who.c_str(), params_.people_blocked_patience);
          people_wait_since = now;
        }
        goal_blocked = true;
        global_path_.clear();
        // planner_patience for a plain failure starts only when the wait for people ends (the person
        // who left may still be in the global costmap for a moment).
        last_plan_ok = now;
        if ((now - people_wait_since).toSec() > params_.people_blocked_patience)
        {
          publishZero();
          server_->setAborted(emptyResult(), "no global plan for people_blocked_patience (" + who + "): " + reason);
          return;
        }
      }
      else
      {
        goal_blocked = false;
        ROS_WARN_THROTTLE(1.0, "navigator: global planning failed: %s", reason.c_str());
        if (global_path_.empty() || globalPlanBlocked())
          global_path_.clear();
        if ((now - last_plan_ok).toSec() > params_.planner_patience)
        {
          publishZero();
          server_->setAborted(emptyResult(), "no global plan for planner_patience: " + reason);
          return;
        }
      }
    }
    const std::string stale = staleReason(now);
    core::PlanResult result;
    if (!stale.empty())
    {
      publishZero();
      ROS_WARN_THROTTLE(1.0, "navigator: watchdog, robot stopped: %s", stale.c_str());
      result.reason = stale;
    }
    else if (global_path_.empty())
    {
      publishZero();
      result.reason = "waiting for a global plan";
      if (goal_blocked)
      {
        result.status = core::PlanStatus::kWaitingForPeople;  // a valid stop, not a failure
        last_valid_cmd = now;
      }
    }
    else
    {
      result = controlOnce(first_cycle);
      first_cycle = false;
      switch (result.status)
      {
        case core::PlanStatus::kGoalReached:
          publishZero();
          ROS_INFO("navigator: goal reached");
          server_->setSucceeded(emptyResult(), "goal reached");
          return;
        case core::PlanStatus::kFollowing:
        case core::PlanStatus::kRotatingToGoal:
          publishCommand(result.v, result.w);
          publishCommandLatency();
          last_valid_cmd = now;
          break;
        case core::PlanStatus::kWaitingForPeople:
          // Stopping for a person is a valid command: it does not count against controller_patience.
          publishZero();
          publishCommandLatency();
          last_valid_cmd = now;
          ROS_INFO_THROTTLE(2.0, "navigator: %s", result.reason.c_str());
          break;
        case core::PlanStatus::kNoAdmissibleTrajectory:
        case core::PlanStatus::kInvalidInput:
          publishZero();
          ROS_WARN_THROTTLE(1.0, "navigator: zero command: %s", result.reason.c_str());
          break;
      }
    }
    if (result.status != core::PlanStatus::kFollowing && result.status != core::PlanStatus::kRotatingToGoal &&
        result.status != core::PlanStatus::kWaitingForPeople && (now - last_valid_cmd).toSec() > params_.controller_patience)
    {
      publishZero();
      ROS_ERROR("navigator: aborting, no valid command for controller_patience (%.1f s): %s",
                params_.controller_patience, result.reason.c_str());
      server_->setAborted(emptyResult(), "no valid command for controller_patience: " + result.reason);
      return;
    }
    move_base_msgs::MoveBaseFeedback feedback;
    if (global_costmap_->getRobotPose(feedback.base_position))
      server_->publishFeedback(feedback);
    rate.sleep();
  }
  publishZero();
  server_->setAborted(emptyResult(), "navigator shutting down");
}

}  // namespace dwa_social
