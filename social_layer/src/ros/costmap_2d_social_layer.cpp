// costmap_2d::Layer adapter of the social layer, built only where costmap_2d exists (ROS Noetic):
// type "social_layer::Costmap2DSocialLayer". Only what costmap_2d forces on it lives here: the Layer
// overrides, enabled_/current_, the master grid as a GridView (gridViewOf, no copy). Parameters
// (loadSocialLayerParams), people in the costmap frame (peopleInFrame: TF at the stamp, latest as a
// fallback, NaN skipped, throttled warnings), dynamic_reconfigure (SocialLayerReconfigure) and the
// rendering (core::SocialLayer) are the very code the project's own host runs and tests.
// Written against the Noetic costmap_2d headers (tf2_ros::Buffer* tf_).
#include <memory>

#include <costmap_2d/costmap_2d.h>
#include <costmap_2d/layer.h>
#include <costmap_2d/layered_costmap.h>
#include <human_tracker/People.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include "social_layer/core/social_layer.h"
#include "social_layer/ros/costmap_2d_grid_view.h"
#include "social_layer/ros/parameters.h"
#include "social_layer/ros/people_conversion.h"
#include "social_layer/ros/social_layer_reconfigure.h"

namespace social_layer
{
class Costmap2DSocialLayer : public costmap_2d::Layer
{
public:
  void onInitialize() override
  {
    ros::NodeHandle nh("~/" + name_);
    core::SocialLayerParams p;
    std::string topic;
    try
    {
      p = loadSocialLayerParams(nh);
      topic = params::getTopic(nh, "people_topic", "people");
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
    problems_ = std::make_unique<PeopleProblems>(name_);
    // costmap_2d skips layers whose enabled_ stays false.
    enabled_ = params::getBool(nh, "enabled", true);
    current_ = true;
    sub_ = nh.subscribe(topic, 5, &Costmap2DSocialLayer::onPeople, this);
    reconfigure_ = std::make_unique<SocialLayerReconfigure>(nh, p, enabled_, name_,
                                                            [this](const core::SocialLayerParams& q, bool enabled) {
                                                              core_->setParams(q);
                                                              enabled_ = enabled;
                                                            });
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
    core::GridView view = gridViewOf(master_grid);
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
    const PeopleInFrame in = peopleInFrame(*tf_, *msg, global, ros::Time::now());
    problems_->report(in, global);
    if (!in.ok())
      return;
    const core::PeopleUpdate u = core_->setPeople(in.people, in.stamp.toSec());
    if (u.skipped_too_fast > 0)
      ROS_WARN_THROTTLE(2.0, "%s: skipped %zu implausible people faster than max_person_speed", name_.c_str(),
                        u.skipped_too_fast);
  }

  std::unique_ptr<core::SocialLayer> core_;
  std::unique_ptr<PeopleProblems> problems_;
  std::unique_ptr<SocialLayerReconfigure> reconfigure_;
  ros::Subscriber sub_;
  std::size_t reported_too_far_ = 0;
};

}  // namespace social_layer

PLUGINLIB_EXPORT_CLASS(social_layer::Costmap2DSocialLayer, costmap_2d::Layer)
