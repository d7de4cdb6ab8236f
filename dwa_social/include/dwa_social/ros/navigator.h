// The navigator node, Debian's stand-in for move_base: a global and a local (rolling) layered costmap
// (social_layer::CostmapHost), the A* global planner and the DWA core; action server `move_base`
// (move_base_msgs/MoveBaseAction) and topic `move_base_simple/goal`; publishes cmd_vel (at smoothing_frequency,
// 20 Hz by default, through core::CommandSmoother), ~global_plan,
// ~local_plan, ~candidate_trajectories, ~critic_scores. A watchdog stops the robot (zero cmd_vel) on
// stale odom, scan, people or local costmap. People (human_tracker/People on ~people_topic) are brought
// into the local costmap's frame (social_layer::peopleInFrame) and handed to the DWA's people prediction
// every cycle. Glue: the goal lifecycle is core::NavigationSupervisor's, the watchdog
// core::staleInputReason's, planning the cores'; this class does the I/O.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <human_tracker/People.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "dwa_social/core/command_smoother.h"
#include "dwa_social/core/global_planner.h"
#include "dwa_social/core/input_watchdog.h"
#include "dwa_social/core/navigation_supervisor.h"
#include "dwa_social/core/people_track.h"
#include "dwa_social/core/planner.h"
#include "dwa_social/core/replan_policy.h"
#include "dwa_social/ros/parameters.h"
#include "dwa_social/ros/plan_transform.h"
#include "dwa_social/ros/planner_reconfigure.h"
#include "social_layer/ros/costmap_host.h"
#include "social_layer/ros/people_conversion.h"

namespace dwa_social
{
class Navigator
{
public:
  //! @throws std::invalid_argument naming a bad parameter; std::runtime_error when a plugin fails.
  Navigator(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~Navigator();

private:
  using ActionServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

  void execute(const move_base_msgs::MoveBaseGoalConstPtr& goal);
  void simpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg);
  void peopleCallback(const human_tracker::People::ConstPtr& msg);
  //! The people for this cycle with their ages at `now` (empty when none or older than people_timeout).
  std::vector<core::PredictedPerson> peopleAt(const ros::Time& now) const;

  //! Why the robot must not drive now ("" when odom, scan, people and the local costmap are fresh).
  std::string staleReason(const ros::Time& now) const;
  //! Goal in the global costmap frame; false with a reason when it cannot be transformed / is invalid.
  bool toGlobalFrame(const geometry_msgs::PoseStamped& in, geometry_msgs::PoseStamped& out, std::string& reason);
  //! Plan on the global costmap from the robot to goal_global_; publishes ~global_plan. The followed
  //! plan is kept unless the replan policy (replan_hysteresis) prefers the new one.
  bool planGlobal(std::string& reason);
  //! Is a tracked person within blocked_goal_radius of the goal (then the robot waits, not aborts)?
  //! `who` describes the person for the log.
  bool goalBlockedByPerson(std::string& who);
  //! Planning failed while people are tracked: their bodies (lethal in the global costmap's social
  //! layer) may close the only route (a person standing in a door), so the robot waits as for a
  //! blocked goal. False without tracked people (then planner_patience applies).
  bool routeBlockedByPeople(std::string& who);
  bool globalPlanBlocked();
  //! After make_room_after s of waiting for people: pick a make-room point in the local costmap
  //! (core::makeRoomTarget) and tell the supervisor whether the robot drives there.
  void startMakingRoom(const ros::Time& now);
  //! One DWA cycle on the local costmap; publishes cmd_vel and the tuning topics.
  core::PlanResult controlOnce(bool first_cycle);
  //! Zero cmd_vel at once (never smoothed); the next drive command ramps from rest.
  void publishZero();
  //! The planner's command: starts the smoother's ramp and publishes its first substep.
  void publishCommand(double v, double w);
  //! The smoother's next substep (between control cycles).
  void publishSmoothed();
  //! After a planned command was published: ~cmd_latency = now - stamp of the newest scan the local
  //! costmap had incorporated when controlOnce computed it (nothing when no scan was incorporated).
  void publishCommandLatency();
  move_base_msgs::MoveBaseResult emptyResult() const { return move_base_msgs::MoveBaseResult(); }

  ros::NodeHandle nh_, pnh_;
  ros_glue::NavigatorParams params_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  std::unique_ptr<social_layer::CostmapHost> global_costmap_, local_costmap_;
  std::mutex planner_mutex_;  // planner_ (control thread) vs dynamic_reconfigure
  std::unique_ptr<core::Planner> planner_;
  std::unique_ptr<core::GlobalPlanner> global_planner_;
  core::ReplanPolicy replan_policy_;
  std::unique_ptr<core::CommandSmoother> smoother_;  // cmd_vel between cycles (only the action thread)
  std::unique_ptr<core::NavigationSupervisor> supervisor_;  // goal lifecycle (only the action thread)
  std::unique_ptr<ros_glue::PlannerReconfigure> reconfigure_;

  ros::Publisher cmd_pub_, global_plan_pub_, local_plan_pub_, candidates_pub_, scores_pub_, action_goal_pub_;
  ros::Publisher runner_up_pub_;  // ~critic_scores_runner_up (only when subscribed)
  ros::Publisher cycle_time_pub_;  // ~cycle_time, std_msgs/Float64, s
  ros::Publisher cmd_latency_pub_;  // ~cmd_latency, std_msgs/Float64, s (scan stamp -> cmd_vel publish)
  double command_observation_stamp_ = -1.0;  // s, newest scan in the local costmap of the last controlOnce
  unsigned long deadline_misses_ = 0;
  //! Standing while following (|v| below the stall relaxation's stall_speed) is reported every this many s.
  static constexpr double kStandstillReport = 5.0;
  double standing_for_ = 0.0;  // s, consecutive cycles following with |v| < stall_speed
  double standstill_next_report_ = kStandstillReport;  // s of standing_for_ of the next log line
  ros::Subscriber odom_sub_, scan_sub_, simple_goal_sub_, people_sub_;

  mutable std::mutex state_mutex_;  // odom / scan state from subscriber threads
  double odom_v_ = 0.0, odom_w_ = 0.0;
  ros::Time odom_stamp_, scan_stamp_;
  bool have_odom_ = false, have_scan_ = false;
  core::PeopleTrack people_;  // local costmap frame; ROS time of stamp and reception (the watchdog)
  social_layer::PeopleProblems people_problems_{ "navigator" };

  geometry_msgs::PoseStamped goal_global_;
  core::Path2 global_path_;  // global frame
  core::Pose2 make_room_goal_;  // local costmap frame, while supervisor_->makingRoom()
  core::Path2 make_room_path_;  // local costmap frame: robot -> make_room_goal_
  bool controlled_make_room_ = false;  // the planner's goal is make_room_goal_ (a switch calls setGoal)
  std::unique_ptr<ActionServer> server_;
};

}  // namespace dwa_social
