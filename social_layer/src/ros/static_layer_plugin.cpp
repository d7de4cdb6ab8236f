// social_layer::StaticLayer plugin: a latched nav_msgs/OccupancyGrid into the core static layer.
// A non-rolling costmap takes the map's geometry; a rolling one in another frame gets the
// costmap->map transform from TF each cycle.
#include <cmath>

#include <nav_msgs/OccupancyGrid.h>
#include <pluginlib/class_list_macros.hpp>
#include <tf2/utils.h>

#include "social_layer/core/static_layer.h"
#include "social_layer/ros/layer_plugin.h"
#include "social_layer/ros/parameters.h"

namespace social_layer
{
class StaticLayer : public social_layer::Layer
{
public:
  std::shared_ptr<core::Layer> coreLayer() const override { return core_; }

protected:
  void onInitialize() override
  {
    params::checkKeys(nh_, { "enabled", "map_topic", "first_map_only", "lethal_cost_threshold", "unknown_cost_value",
                             "track_unknown_space", "trinary_costmap", "use_maximum" },
                      { "subscribe_to_updates" });
    core::StaticLayerParams p;
    p.lethal_cost_threshold = params::getInt(nh_, "lethal_cost_threshold", p.lethal_cost_threshold);
    p.unknown_cost_value = params::getInt(nh_, "unknown_cost_value", p.unknown_cost_value);
    p.track_unknown_space =
        params::getBool(nh_, "track_unknown_space", context_.layered_costmap->isTrackingUnknown());
    p.trinary_costmap = params::getBool(nh_, "trinary_costmap", p.trinary_costmap);
    p.use_maximum = params::getBool(nh_, "use_maximum", p.use_maximum);
    first_map_only_ = params::getBool(nh_, "first_map_only", false);
    try
    {
      core_ = std::make_shared<core::StaticLayer>(p);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument("parameter " + nh_.getNamespace() + "/" + e.what());
    }
    core_->setEnabled(params::getBool(nh_, "enabled", true));
    const std::string topic = params::getTopic(nh_, "map_topic", "map");
    sub_ = context_.costmap_nh.subscribe(topic, 1, &StaticLayer::onMap, this);
    ROS_INFO("%s: waiting for the map on %s", name_.c_str(), context_.costmap_nh.resolveName(topic).c_str());
  }

  void beforeUpdate(double) override
  {
    if (!context_.layered_costmap->isRolling() || map_frame_.empty() || map_frame_ == context_.global_frame)
      return;
    try
    {
      const auto t = context_.tf->lookupTransform(map_frame_, context_.global_frame, ros::Time(0));
      core_->setCostmapToMapTransform(t.transform.translation.x, t.transform.translation.y,
                                      tf2::getYaw(t.transform.rotation));
    }
    catch (const tf2::TransformException& e)
    {
      ROS_WARN_THROTTLE(2.0, "%s: no transform %s -> %s, using the last one: %s", name_.c_str(),
                        context_.global_frame.c_str(), map_frame_.c_str(), e.what());
    }
  }

private:
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg)
  {
    if (first_map_only_ && core_->hasMap())
      return;
    core::OccupancyMap map;
    map.width = msg->info.width;
    map.height = msg->info.height;
    map.resolution = msg->info.resolution;
    map.origin_x = msg->info.origin.position.x;
    map.origin_y = msg->info.origin.position.y;
    map.data = std::vector<std::int8_t>(msg->data.begin(), msg->data.end());
    if (!(map.resolution > 0.0) || std::abs(tf2::getYaw(msg->info.origin.orientation)) > 1e-6)
    {
      ROS_ERROR("%s: refusing the map: resolution %.3f must be > 0 and the origin yaw 0", name_.c_str(),
                map.resolution);
      return;
    }
    if (!context_.layered_costmap->isRolling() && msg->header.frame_id != context_.global_frame)
      ROS_WARN_ONCE("%s: map frame '%s' differs from the costmap's global_frame '%s' of a static costmap",
                    name_.c_str(), msg->header.frame_id.c_str(), context_.global_frame.c_str());
    try
    {
      std::lock_guard<std::mutex> lock(*context_.costmap_mutex);
      core_->setMap(map);
      map_frame_ = msg->header.frame_id;
      if (!context_.layered_costmap->isRolling())
        context_.layered_costmap->resizeMap(map.width, map.height, map.resolution, map.origin_x, map.origin_y);
    }
    catch (const std::invalid_argument& e)
    {
      ROS_ERROR("%s: refusing the map: %s", name_.c_str(), e.what());
      return;
    }
    ROS_INFO("%s: map %ux%u cells at %.3f m/cell", name_.c_str(), map.width, map.height, map.resolution);
  }

  std::shared_ptr<core::StaticLayer> core_;
  ros::Subscriber sub_;
  bool first_map_only_ = false;
  std::string map_frame_;
};

}  // namespace social_layer

PLUGINLIB_EXPORT_CLASS(social_layer::StaticLayer, social_layer::Layer)
