// costmap_2d::Layer adapter of the social layer, built only where costmap_2d exists (ROS Noetic):
// type "social_layer::Costmap2DSocialLayer". Thin by design: parameters, the People subscription and TF
// here; bounds, expiry and rendering are the very same core::SocialLayer the project's own host runs,
// drawing into costmap_2d's master grid through a GridView (no copy of the grid, no second copy of the
// personal-space code). Written against the Noetic costmap_2d headers (tf2_ros::Buffer* tf_).
#include <memory>

#include <costmap_2d/costmap_2d.h>
#include <costmap_2d/layer.h>
#include <costmap_2d/layered_costmap.h>
#include <human_tracker/People.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include "social_layer/core/social_layer.h"
#include "social_layer/ros/parameters.h"
#include "social_layer/ros/people_conversion.h"

namespace social_layer
{
class Costmap2DSocialLayer : public costmap_2d::Layer
{
public:
  void onInitialize() override
  {
    ros::NodeHandle nh("~/" + name_);
    core::SocialLayerParams p;
    try
    {
      p = loadSocialLayerParams(nh);
    }
    catch (const std::invalid_argument& e)
    {
      // costmap_2d cannot refuse a plugin at startup: say so loudly and keep the layer disabled.
      ROS_FATAL("%s: %s; the social layer is DISABLED", name_.c_str(), e.what());
      enabled_ = false;
      current_ = false;
      return;
    }
    core_ = std::make_unique<core::SocialLayer>(p, [] { return ros::Time::now().toSec(); });
    // costmap_2d skips layers whose enabled_ stays false.
    enabled_ = params::getBool(nh, "enabled", true);
    current_ = true;
    std::string topic;
    try
    {
      topic = params::getTopic(nh, "people_topic", "people");
    }
    catch (const std::invalid_argument& e)
    {
      ROS_FATAL("%s: %s; the social layer is DISABLED", name_.c_str(), e.what());
      enabled_ = false;
      current_ = false;
      return;
    }
    sub_ = nh.subscribe(topic, 5, &Costmap2DSocialLayer::onPeople, this);
  }

  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y, double* max_x,
                    double* max_y) override
  {
    if (!enabled_ || !core_)
      return;
    core_->updateBounds(robot_x, robot_y, robot_yaw, min_x, min_y, max_x, max_y);
    const std::size_t too_far = core_->droppedTooFar();
    if (too_far > reported_too_far_)
      ROS_WARN_THROTTLE(5.0, "%s: dropped implausible people farther than max_person_range from the robot (%zu in all)",
                        name_.c_str(), too_far);
    reported_too_far_ = too_far;
  }

  void updateCosts(costmap_2d::Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) override
  {
    if (!enabled_ || !core_)
      return;
    core::GridView view;
    view.data = master_grid.getCharMap();
    view.size_x = master_grid.getSizeInCellsX();
    view.size_y = master_grid.getSizeInCellsY();
    view.resolution = master_grid.getResolution();
    view.origin_x = master_grid.getOriginX();
    view.origin_y = master_grid.getOriginY();
    core_->renderInto(view, core::CellWindow{ min_i, min_j, max_i, max_j });
  }

  void reset() override
  {
    if (core_)
      core_->reset();
  }

private:
  void onPeople(const human_tracker::People::ConstPtr& msg)
  {
    const std::string global = layered_costmap_->getGlobalFrameID();
    geometry_msgs::TransformStamped t;
    try
    {
      t = tf_->lookupTransform(global, msg->header.frame_id, msg->header.stamp, ros::Duration(0.05));
    }
    catch (const tf2::TransformException& e)
    {
      ROS_WARN_THROTTLE(2.0, "%s: dropping people: no transform %s -> %s: %s", name_.c_str(),
                        msg->header.frame_id.c_str(), global.c_str(), e.what());
      return;
    }
    const core::PeopleUpdate u = core_->setPeople(toPersonStates(*msg, t), msg->header.stamp.toSec());
    if (u.skipped_non_finite > 0)
      ROS_WARN_THROTTLE(2.0, "%s: skipped %zu people with NaN/inf values", name_.c_str(), u.skipped_non_finite);
    if (u.skipped_too_fast > 0)
      ROS_WARN_THROTTLE(2.0, "%s: skipped %zu implausible people faster than max_person_speed", name_.c_str(),
                        u.skipped_too_fast);
  }

  std::unique_ptr<core::SocialLayer> core_;
  ros::Subscriber sub_;
  std::size_t reported_too_far_ = 0;
};

}  // namespace social_layer

PLUGINLIB_EXPORT_CLASS(social_layer::Costmap2DSocialLayer, costmap_2d::Layer)
