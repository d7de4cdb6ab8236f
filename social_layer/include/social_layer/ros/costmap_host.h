// One layered costmap configured and run like costmap_2d's Costmap2DROS: parameters from a namespace
// (global_frame, robot_base_frame, width, height, resolution, origin_x, origin_y, rolling_window,
// update_frequency, publish_frequency, footprint or robot_radius, footprint_padding,
// transform_tolerance, track_unknown_space, always_send_full_costmap, plugins: [{name, type}]),
// layers loaded with pluginlib (base social_layer::Layer), the robot pose from TF, and publishers for
// ~costmap (nav_msgs/OccupancyGrid), ~costmap_updates (map_msgs/OccupancyGridUpdate) and ~footprint.
// Used by costmap_node and hosted in-process by the navigator.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include "social_layer/core/layered_costmap.h"
#include "social_layer/core/problem_counter.h"
#include "social_layer/ros/layer_plugin.h"

namespace social_layer
{
struct CostmapHostParams
{
  std::string global_frame = "map";
  std::string robot_base_frame = "base_link";
  double transform_tolerance = 0.3;  // s, maximum age of the robot pose (not checked for a static, zero-stamp one)
  double update_frequency = 5.0;  // Hz, 0 = the owner calls updateOnce()
  double publish_frequency = 0.0;  // Hz, 0 = do not publish the grid
  double width = 10.0;  // m
  double height = 10.0;  // m
  double resolution = 0.05;  // m/cell
  double origin_x = 0.0;  // m
  double origin_y = 0.0;  // m
  bool rolling_window = false;
  bool track_unknown_space = false;
  bool always_send_full_costmap = false;
  double footprint_padding = 0.01;  // m
  double robot_radius = 0.46;  // m, used when no footprint is given
  std::string footprint;  // costmap_2d footprint string, empty = circle of robot_radius
};

class CostmapHost
{
public:
  //! @param nh the costmap's namespace (e.g. "~" or "~local_costmap")
  //! @throws std::invalid_argument naming the bad parameter; std::runtime_error when a plugin fails
  CostmapHost(const std::string& name, ros::NodeHandle nh, tf2_ros::Buffer& tf);
  ~CostmapHost();

  void start();  // update and publish timers
  void stop();
  //! Robot pose from TF + one layered update. False (and a throttled warning) when TF is missing or older
  //! than transform_tolerance; a zero-stamp (static) transform has no age, as in Costmap2DROS.
  bool updateOnce();
  void publishOnce();

  core::LayeredCostmap& layeredCostmap() { return *layered_; }
  const core::LayeredCostmap& layeredCostmap() const { return *layered_; }
  //! Hold while reading the costmap from another thread.
  std::mutex& mutex() { return mutex_; }
  bool getRobotPose(geometry_msgs::PoseStamped& pose) const;
  const std::string& globalFrame() const { return params_.global_frame; }
  const std::string& robotBaseFrame() const { return params_.robot_base_frame; }
  const CostmapHostParams& params() const { return params_; }
  //! All layers current and the last successful update recent (3 update periods, at least 1 s).
  bool isCurrent() const;
  //! ROS time (s) of the last successful update, 0 before the first. Lock-free (atomic): safe from any
  //! thread without mutex().
  double lastUpdateTime() const { return last_update_time_.load(); }
  //! Stamp (ROS time, s) of the newest sensor observation (scan) the costmap's obstacle layers had
  //! incorporated at the last successful update; -1 before any (or without an obstacle layer). Set under
  //! mutex() with the grid, so read under mutex() it belongs to the grid being read. Atomic.
  double newestObservationStamp() const { return newest_observation_stamp_.load(); }
  //! Why the costmap is not current ("" when it is).
  std::string staleReason() const;

private:
  void loadParams();
  void loadPlugins();

  std::string name_;
  ros::NodeHandle nh_;
  tf2_ros::Buffer& tf_;
  CostmapHostParams params_;
  std::unique_ptr<core::LayeredCostmap> layered_;
  pluginlib::ClassLoader<social_layer::Layer> loader_;
  std::vector<boost::shared_ptr<social_layer::Layer>> plugins_;
  mutable std::mutex mutex_;
  ros::Publisher costmap_pub_, updates_pub_, footprint_pub_;
  ros::Timer update_timer_, publish_timer_;
  std::atomic<double> last_update_time_{ 0.0 };  // written under mutex_, read from other threads
  std::atomic<double> newest_observation_stamp_{ -1.0 };
  core::CellWindow dirty_;
  bool dirty_any_ = false;
  bool need_full_ = true;
  double published_origin_x_ = 0.0, published_origin_y_ = 0.0;
  unsigned published_size_x_ = 0, published_size_y_ = 0;
  geometry_msgs::PoseStamped last_pose_;
  mutable core::ProblemCounter problems_{ 2.0 };  // one throttle per warning kind of this host
};

}  // namespace social_layer
