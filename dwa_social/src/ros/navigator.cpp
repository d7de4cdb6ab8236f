#include "dwa_social/ros/navigator.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Float64MultiArray.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <visualization_msgs/MarkerArray.h>

#include "dwa_social/core/goal_blockage.h"
#include "dwa_social/core/make_room.h"
#include "dwa_social/ros/visualization.h"
#include "social_layer/core/inflation_layer.h"
#include "social_layer/ros/people_conversion.h"

namespace dwa_social
{
namespace
{
bool finiteQuaternion(const geometry_msgs::Quaternion& q)
{
  const double n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  return std::isfinite(n) && std::fabs(n - 1.0) < 1e-2;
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
  smoother_ = std::make_unique<core::CommandSmoother>(
      core::smoothingSubsteps(params_.controller_frequency, params_.smoothing_frequency));
  core::SupervisorParams supervisor;
  supervisor.planner_frequency = params_.planner_frequency;
  supervisor.planner_patience = params_.planner_patience;
  supervisor.controller_patience = params_.controller_patience;
  supervisor.people_blocked_patience = params_.people_blocked_patience;
  supervisor.make_room = params_.makeRoom();
  supervisor_ = std::make_unique<core::NavigationSupervisor>(supervisor);
  const double period = 1.0 / params_.controller_frequency;
  core::PlannerParams planner_params = ros_glue::loadPlannerParams(ros::NodeHandle(pnh_, "DWASocialPlannerROS"), period);
  const social_layer::core::SocialLayerParams layer =
      ros_glue::costmapSocialLayerParams(ros::NodeHandle(pnh_, "local_costmap"), "social_layer::SocialLayer", "navigator");
  planner_params.prediction.personal_space = layer.personal_space;
  planner_params.prediction.max_person_speed = layer.max_person_speed;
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
  runner_up_pub_ = pnh_.advertise<std_msgs::Float64MultiArray>("critic_scores_runner_up", 1);
  cycle_time_pub_ = pnh_.advertise<std_msgs::Float64>("cycle_time", 10);
  cmd_latency_pub_ = pnh_.advertise<std_msgs::Float64>("cmd_latency", 10);
  action_goal_pub_ = nh_.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
  odom_sub_ = nh_.subscribe("odom", 10, &Navigator::odomCallback, this);
  scan_sub_ = nh_.subscribe("scan", 10, &Navigator::scanCallback, this);
  simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &Navigator::simpleGoal, this);
  people_sub_ = nh_.subscribe(params_.people_topic, 5, &Navigator::peopleCallback, this);

  reconfigure_ = std::make_unique<ros_glue::PlannerReconfigure>(ros::NodeHandle(pnh_, "DWASocialPlannerROS"),
                                                                *planner_, planner_mutex_, "navigator");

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
  const social_layer::PeopleInFrame in = social_layer::peopleInFrame(tf_, *msg, local_frame, ros::Time::now());
  people_problems_.report(in, local_frame);
  if (!in.ok())
    return;
  std::lock_guard<std::mutex> lock(state_mutex_);
  people_.set(in.people, in.stamp.toSec(), ros::Time::now().toSec());
}

std::vector<core::PredictedPerson> Navigator::peopleAt(const ros::Time& now) const
{
  std::lock_guard<std::mutex> lock(state_mutex_);
  bool too_old = false;
  std::vector<core::PredictedPerson> out = people_.at(now.toSec(), params_.people_timeout, &too_old);
  if (too_old)
    ROS_WARN_THROTTLE(5.0, "navigator: people are %.2f s old (people_timeout %.2f s), not predicted",
                      people_.age(now.toSec()), params_.people_timeout);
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
  core::WatchdogParams p;
  p.odom_timeout = params_.odom_timeout;
  p.scan_timeout = params_.scan_timeout;
  p.people_watchdog_timeout = params_.people_watchdog_timeout;
  p.costmap_timeout = params_.costmap_timeout;
  core::WatchdogInputs in;
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    in.have_odom = have_odom_;
    in.odom_stamp = odom_stamp_.toSec();
    in.have_scan = have_scan_;
    in.scan_stamp = scan_stamp_.toSec();
    in.have_people = people_.received();
    in.people_received = people_.lastReceived();
  }
  in.costmap_update_time = local_costmap_->lastUpdateTime();  // atomic
  in.odom_topic = odom_sub_.getTopic();
  in.scan_topic = scan_sub_.getTopic();
  in.people_topic = people_sub_.getTopic();
  const std::string stale = core::staleInputReason(p, in, now.toSec());
  if (!stale.empty())
    return stale;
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
  core::Path2 no_path;
  core::Pose2 goal_local;
  std::string reason;
  if (!ros_glue::planInFrame(tf_, local_costmap_->globalFrame(), global_costmap_->globalFrame(), {},
                             ros_glue::toPose2(goal_global_.pose), ros::Duration(0.0), no_path, goal_local, reason))
    return false;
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

void Navigator::startMakingRoom(const ros::Time& now)
{
  geometry_msgs::PoseStamped robot;
  std::string why = "no robot pose in the local costmap frame";
  std::optional<core::Pose2> target;
  if (local_costmap_->getRobotPose(robot))
  {
    std::lock_guard<std::mutex> lock(local_costmap_->mutex());
    target = core::makeRoomTarget(ros_glue::toPose2(robot.pose), peopleAt(now),
                                  local_costmap_->layeredCostmap().costmap().view(), params_.makeRoom(), &why);
  }
  if (!target)
  {
    ROS_INFO_THROTTLE(5.0, "navigator: waited %.1f s for people; not making room: %s", params_.make_room_after,
                      why.c_str());
    supervisor_->makeRoomUnavailable(now.toSec());
    return;
  }
  make_room_goal_ = *target;
  make_room_path_ = { { robot.pose.position.x, robot.pose.position.y }, { target->x, target->y } };
  ROS_INFO("navigator: waited %.1f s for people without a global plan; making room: driving %.2f m to "
           "(%.2f, %.2f) in '%s' (make_room_distance %.1f m)",
           params_.make_room_after, std::hypot(target->x - robot.pose.position.x, target->y - robot.pose.position.y),
           target->x, target->y, local_costmap_->globalFrame().c_str(), params_.make_room_distance);
  supervisor_->beginMakingRoom(now.toSec());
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

namespace
{
geometry_msgs::Twist toTwist(const core::VelocityCommand& c)
{
  geometry_msgs::Twist cmd;
  cmd.linear.x = c.v;
  cmd.angular.z = c.w;
  return cmd;
}
}  // namespace

void Navigator::publishCommand(double v, double w)
{
  if (!smoother_->setTarget(v, w))
  {
    ROS_ERROR_THROTTLE(1.0, "navigator: non-finite command (v=%f, w=%f) not published; robot stopped", v, w);
    publishZero();
    return;
  }
  publishSmoothed();  // the ramp's first substep
}

void Navigator::publishSmoothed()
{
  cmd_pub_.publish(toTwist(smoother_->next()));
}

void Navigator::publishZero()
{
  smoother_->stop();
  cmd_pub_.publish(toTwist(smoother_->last()));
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
  core::Path2 local_path;
  core::Pose2 goal_local;
  const bool making_room = supervisor_->makingRoom();
  if (making_room)
  {
    local_path = make_room_path_;  // already in the local frame
    goal_local = make_room_goal_;
  }
  else if (!ros_glue::planInFrame(tf_, local_frame, global_costmap_->globalFrame(), global_path_,
                                  ros_glue::toPose2(goal_global_.pose), ros::Duration(0.0), local_path, goal_local,
                                  result.reason))
    return result;
  // A switch between the goal and a make-room point is a new goal for the planner.
  if (making_room != controlled_make_room_)
    first_cycle = true;
  controlled_make_room_ = making_room;
  double v, w;
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    v = odom_v_;
    w = odom_w_;
  }
  const std::vector<core::PredictedPerson> people = peopleAt(ros::Time::now());
  std::lock_guard<std::mutex> planner_lock(planner_mutex_);
  const core::PeopleInput people_in = planner_->setPeople(people);
  // No relaxing of personal spaces to reach a goal a person stands on (that is a wait, not a stall),
  // nor to make room for a person.
  planner_->allowStallRelaxation(!making_room && (params_.blocked_goal_radius <= 0.0 ||
                                                  core::personOnGoal(goal_local, people, params_.blocked_goal_radius) < 0));
  if (people_in.skipped_non_finite > 0)
    ROS_WARN_THROTTLE(2.0, "navigator: %zu people with non-finite position or velocity not predicted",
                      people_in.skipped_non_finite);
  if (people_in.skipped_too_fast > 0)
    ROS_WARN_THROTTLE(2.0, "navigator: %zu people faster than max_person_speed (%.1f m/s, the social layer's) not predicted",
                      people_in.skipped_too_fast, planner_->params().prediction.max_person_speed);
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
    result = planner_->computeVelocityCommands(ros_glue::toPose2(robot.pose), v, w, local_costmap_->layeredCostmap().costmap().view());
  }
  std_msgs::Header header;
  header.frame_id = local_frame;
  header.stamp = ros::Time::now();
  if (result.best >= 0)
    local_plan_pub_.publish(ros_glue::toPath(planner_->candidates()[static_cast<std::size_t>(result.best)], header));
  if (params_.publish_candidates && candidates_pub_.getNumSubscribers() > 0)
    candidates_pub_.publish(ros_glue::candidateMarkers(*planner_, header));
  scores_pub_.publish(ros_glue::criticScores(*planner_, result));
  if (runner_up_pub_.getNumSubscribers() > 0)
    runner_up_pub_.publish(ros_glue::runnerUpScores(*planner_, result));
  // A robot standing while it follows a plan (neither waiting for people nor failing) says why, every
  // kStandstillReport s of it: which moving trajectories were refused and by what.
  // "standing" as the stall relaxation counts it (its stall_speed)
  const double standing_speed = planner_->params().stall.stall_speed;
  const bool standing = result.status == core::PlanStatus::kFollowing && std::fabs(result.v) < standing_speed;
  standing_for_ = standing && !first_cycle ? standing_for_ + 1.0 / params_.controller_frequency : 0.0;
  if (standing_for_ >= standstill_next_report_)
  {
    ROS_INFO("navigator: standing for %.0f s while following the plan (v %.2f w %.2f, social weights x%.3f): %s",
             standing_for_, result.v, result.w, planner_->socialScale(),
             planner_->describeStandstill(standing_speed).c_str());
    standstill_next_report_ += kStandstillReport;
  }
  if (standing_for_ == 0.0)
    standstill_next_report_ = kStandstillReport;
  // the stall relaxation's scale changed, a back-up out of a corner began / was refused
  for (const std::string& note : planner_->takeLogNotes())
    ROS_INFO("navigator: %s", note.c_str());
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
  core::NavigationSupervisor& sup = *supervisor_;
  sup.start(ros::Time::now().toSec());
  // The loop runs once per control period; between two cycles the smoother's substeps are published at
  // smoothing_frequency (with substeps = 1 this is the control rate and the command is held).
  ros::Rate rate(params_.controller_frequency * smoother_->substeps());
  smoother_->stop();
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
          sup.abort(reason);
          server_->setAborted(emptyResult(), reason);
          return;
        }
        ROS_INFO("navigator: goal replaced by (%.2f, %.2f)", goal_global_.pose.position.x, goal_global_.pose.position.y);
        global_path_.clear();
        sup.start(ros::Time::now().toSec());
      }
      else
      {
        publishZero();
        ROS_INFO("navigator: goal cancelled");
        sup.preempt();
        server_->setPreempted();
        return;
      }
    }
    const ros::Time now = ros::Time::now();
    // Global plan: at planner_frequency, when missing, and when the route became blocked.
    if (sup.planDue(now.toSec(), !global_path_.empty()) || globalPlanBlocked())
    {
      std::string who;
      const bool planned = planGlobal(reason);
      const bool people_block = !planned && (goalBlockedByPerson(who) || routeBlockedByPeople(who));
      const core::PlanDecision d = sup.onPlanAttempt(now.toSec(), planned, people_block, who, reason);
      switch (d.outcome)
      {
        case core::PlanDecision::Outcome::kPlanned:
          break;
        case core::PlanDecision::Outcome::kWaitingForPeople:
          // People on the goal or across the route: stand, replan at planner_frequency.
          if (d.wait_began)
            ROS_INFO("navigator: no global plan (%s) with %s; waiting (up to people_blocked_patience %.0f s)",
                     reason.c_str(), who.c_str(), params_.people_blocked_patience);
          global_path_.clear();
          if (d.make_room)
            startMakingRoom(now);
          break;
        case core::PlanDecision::Outcome::kFailed:
          ROS_WARN_THROTTLE(1.0, "navigator: global planning failed: %s", reason.c_str());
          if (global_path_.empty() || globalPlanBlocked())
            global_path_.clear();
          break;
      }
      if (d.abort)
      {
        publishZero();
        server_->setAborted(emptyResult(), d.reason);
        return;
      }
    }
    const bool first_cycle = sup.firstCycle();
    const core::CycleDecision c = sup.onCycle(now.toSec(), staleReason(now), !global_path_.empty(),
                                              [&] { return controlOnce(first_cycle); });
    if (c.command == core::CycleDecision::Command::kDrive)
      publishCommand(c.result.v, c.result.w);
    else
      publishZero();
    if (c.planned_command)
      publishCommandLatency();
    switch (c.note)
    {
      case core::CycleDecision::Note::kNone:
        break;
      case core::CycleDecision::Note::kWatchdog:
        ROS_WARN_THROTTLE(1.0, "navigator: watchdog, robot stopped: %s", c.result.reason.c_str());
        break;
      case core::CycleDecision::Note::kWaitingForPeople:
        ROS_INFO_THROTTLE(2.0, "navigator: %s", c.result.reason.c_str());
        break;
      case core::CycleDecision::Note::kMadeRoom:
        ROS_INFO("navigator: %s", c.result.reason.c_str());
        break;
      case core::CycleDecision::Note::kZeroCommand:
        ROS_WARN_THROTTLE(1.0, "navigator: zero command: %s", c.result.reason.c_str());
        break;
    }
    if (c.state == core::GoalState::kSucceeded)
    {
      ROS_INFO("navigator: goal reached");
      server_->setSucceeded(emptyResult(), c.reason);
      return;
    }
    if (c.state == core::GoalState::kAborted)
    {
      ROS_ERROR("navigator: aborting: %s (controller_patience %.1f s)", c.reason.c_str(), params_.controller_patience);
      server_->setAborted(emptyResult(), c.reason);
      return;
    }
    move_base_msgs::MoveBaseFeedback feedback;
    if (global_costmap_->getRobotPose(feedback.base_position))
      server_->publishFeedback(feedback);
    for (int k = 1; k < smoother_->substeps() && nh_.ok(); ++k)
    {
      rate.sleep();
      publishSmoothed();
    }
    rate.sleep();
  }
  publishZero();
  sup.abort("navigator shutting down");
  server_->setAborted(emptyResult(), "navigator shutting down");
}

}  // namespace dwa_social
