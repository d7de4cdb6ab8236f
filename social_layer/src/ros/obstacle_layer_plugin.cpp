// social_layer::ObstacleLayer plugin: LaserScan observation sources (costmap_2d's parameter names)
// turned into core observations in the costmap frame by TF at the scan stamp.
#include <cmath>
#include <sstream>

#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/LaserScan.h>
#include <tf2/utils.h>

#include "social_layer/core/obstacle_layer.h"
#include "social_layer/core/problem_counter.h"
#include "social_layer/ros/layer_plugin.h"
#include "social_layer/ros/parameters.h"

namespace social_layer
{
class ObstacleLayer : public social_layer::Layer
{
public:
  std::shared_ptr<core::Layer> coreLayer() const override { return core_; }

protected:
  struct Source
  {
    std::string name;
    std::string sensor_frame;
    bool marking = true;
    bool clearing = true;
    bool inf_is_valid = false;
    double obstacle_range = 2.5;  // m
    double raytrace_range = 3.0;  // m
    ros::Subscriber sub;
  };

  void onInitialize() override
  {
    std::set<std::string> known = { "enabled", "observation_sources", "track_unknown_space",
                                    "footprint_clearing_enabled", "combination_method", "obstacle_range",
                                    "raytrace_range", "max_obstacle_height" };
    const std::string sources = params::getString(nh_, "observation_sources", "");
    std::istringstream names(sources);
    std::string n;
    std::vector<std::string> source_names;
    while (names >> n)
    {
      source_names.push_back(n);
      known.insert(n);
    }
    params::checkKeys(nh_, known, {});

    core::ObstacleLayerParams p;
    p.track_unknown_space = params::getBool(nh_, "track_unknown_space", context_.layered_costmap->isTrackingUnknown());
    p.footprint_clearing_enabled = params::getBool(nh_, "footprint_clearing_enabled", true);
    p.combination_method = params::getInt(nh_, "combination_method", 1);
    const double obstacle_range = params::getDouble(nh_, "obstacle_range", 2.5);
    const double raytrace_range = params::getDouble(nh_, "raytrace_range", 3.0);

    double expected_rate = 0.0;
    for (const auto& name : source_names)
    {
      ros::NodeHandle snh(nh_, name);
      params::checkKeys(snh, { "topic", "sensor_frame", "data_type", "marking", "clearing", "inf_is_valid",
                               "obstacle_range", "raytrace_range", "expected_update_rate", "observation_persistence",
                               "min_obstacle_height", "max_obstacle_height" },
                        {});
      auto s = std::make_unique<Source>();
      s->name = name;
      const std::string type = params::getString(snh, "data_type", "LaserScan");
      if (type != "LaserScan")
        throw std::invalid_argument("parameter " + snh.resolveName("data_type") + " is '" + type +
                                    "': only LaserScan sources are supported");
      s->sensor_frame = params::getString(snh, "sensor_frame", "");
      s->marking = params::getBool(snh, "marking", true);
      s->clearing = params::getBool(snh, "clearing", true);
      s->inf_is_valid = params::getBool(snh, "inf_is_valid", false);
      s->obstacle_range = params::getDouble(snh, "obstacle_range", obstacle_range);
      s->raytrace_range = params::getDouble(snh, "raytrace_range", raytrace_range);
      if (!(s->obstacle_range > 0.0) || !(s->raytrace_range > 0.0))
        throw std::invalid_argument("parameter " + snh.resolveName("obstacle_range") +
                                    " and raytrace_range must be > 0 m");
      const double rate = params::getDouble(snh, "expected_update_rate", 0.0);
      if (rate < 0.0)
        throw std::invalid_argument("parameter " + snh.resolveName("expected_update_rate") + " must be >= 0 s");
      expected_rate = std::max(expected_rate, rate);
      const std::string topic = params::getTopic(snh, "topic", name);
      Source* raw = s.get();
      s->sub = context_.costmap_nh.subscribe<sensor_msgs::LaserScan>(
          topic, 5, [this, raw](const sensor_msgs::LaserScan::ConstPtr& m) { onScan(*raw, m); });
      ROS_INFO("%s: laser source %s on %s", name_.c_str(), name.c_str(), context_.costmap_nh.resolveName(topic).c_str());
      sources_.push_back(std::move(s));
    }
    p.expected_update_rate = expected_rate;
    try
    {
      core_ = std::make_shared<core::ObstacleLayer>(p);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument("parameter " + nh_.getNamespace() + "/" + e.what());
    }
    core_->setEnabled(params::getBool(nh_, "enabled", true));
  }

  void beforeUpdate(double now) override
  {
    core_->checkCurrent(now);
    if (!core_->isCurrent())
      ROS_WARN_THROTTLE(2.0, "%s: no laser scan within expected_update_rate: the costmap is stale", name_.c_str());
  }

private:
  void onScan(const Source& s, const sensor_msgs::LaserScan::ConstPtr& scan)
  {
    if (scan->ranges.empty() || !std::isfinite(scan->angle_increment) || scan->angle_increment == 0.0)
    {
      const auto r = problems_.count(s.name + "/bad_scan", wallNow());
      if (r.due)
        ROS_WARN("%s/%s: ignoring a scan with %zu ranges and angle_increment %f (%zu such scans)", name_.c_str(),
                 s.name.c_str(), scan->ranges.size(), scan->angle_increment, r.total);
      return;
    }
    const std::string frame = s.sensor_frame.empty() ? scan->header.frame_id : s.sensor_frame;
    geometry_msgs::TransformStamped t;
    try
    {
      t = context_.tf->lookupTransform(context_.global_frame, frame, scan->header.stamp,
                                       ros::Duration(context_.transform_tolerance));
    }
    catch (const tf2::TransformException& e)
    {
      const auto r = problems_.count(s.name + "/no_tf", wallNow());
      if (r.due)
        ROS_WARN("%s/%s: dropping a scan: no transform %s -> %s at its stamp: %s (%zu scans dropped)", name_.c_str(),
                 s.name.c_str(), frame.c_str(), context_.global_frame.c_str(), e.what(), r.total);
      return;
    }
    core::ScanConversionStats stats;
    core::Observation obs = core::scanToObservation(
        scan->ranges, scan->angle_min, scan->angle_increment, scan->range_min, scan->range_max, s.inf_is_valid,
        t.transform.translation.x, t.transform.translation.y, tf2::getYaw(t.transform.rotation), s.obstacle_range,
        s.raytrace_range, &stats);
    if (!s.marking)
      obs.marking_points.clear();
    if (!s.clearing)
      obs.clearing_points.clear();
    if (stats.nan > 0 && stats.valid == 0 && problems_.count(s.name + "/no_valid_return", wallNow()).due)
      ROS_WARN("%s/%s: scan has no valid return (%zu NaN; %zu such scans)", name_.c_str(), s.name.c_str(), stats.nan,
               problems_.total(s.name + "/no_valid_return"));
    core_->addObservation(obs, scan->header.stamp.toSec());
  }

  static double wallNow() { return ros::WallTime::now().toSec(); }

  std::shared_ptr<core::ObstacleLayer> core_;
  std::vector<std::unique_ptr<Source>> sources_;
  core::ProblemCounter problems_{ 5.0 };  // one throttle per source and problem kind
};

}  // namespace social_layer

PLUGINLIB_EXPORT_CLASS(social_layer::ObstacleLayer, social_layer::Layer)
