// social_layer::SocialLayer plugin: glue between human_tracker/People and the core social layer.
// Subscribes `people_topic`, transforms positions and velocities into the costmap frame by TF at the
// message stamp (latest transform as a fallback, with a warning), and serves dynamic_reconfigure.
#include <memory>
#include <mutex>

#include <dynamic_reconfigure/server.h>
#include <human_tracker/People.h>
#include <pluginlib/class_list_macros.hpp>

#include "social_layer/SocialLayerConfig.h"
#include "social_layer/core/social_layer.h"
#include "social_layer/ros/layer_plugin.h"
#include "social_layer/ros/parameters.h"
#include "social_layer/ros/people_conversion.h"

namespace social_layer
{
class SocialLayer : public social_layer::Layer
{
public:
  std::shared_ptr<core::Layer> coreLayer() const override { return core_; }

protected:
  void onInitialize() override
  {
    params::checkKeys(nh_, { "enabled", "people_topic", "keep_time", "amplitude", "cutoff", "sigma_static",
                             "static_speed_threshold", "velocity_scale", "sigma_min", "side_ratio", "rear_ratio",
                             "body_radius" },
                      {});
    const core::SocialLayerParams p = loadSocialLayerParams(nh_);
    core_ = std::make_shared<core::SocialLayer>(p, [] { return ros::Time::now().toSec(); });
    core_->setEnabled(params::getBool(nh_, "enabled", true));
    const std::string topic = params::getString(nh_, "people_topic", "people");
    sub_ = context_.costmap_nh.subscribe(topic, 5, &SocialLayer::onPeople, this);
    ROS_INFO("%s: personal space of people on %s (keep_time %.2f s)", name_.c_str(),
             context_.costmap_nh.resolveName(topic).c_str(), p.keep_time);

    server_ = std::make_unique<dynamic_reconfigure::Server<SocialLayerConfig>>(reconfigure_mutex_, nh_);
    SocialLayerConfig initial;
    initial.enabled = core_->enabled();
    initial.amplitude = p.personal_space.amplitude;
    initial.cutoff = p.personal_space.cutoff;
    initial.sigma_static = p.personal_space.sigma_static;
    initial.static_speed_threshold = p.personal_space.static_speed_threshold;
    initial.velocity_scale = p.personal_space.velocity_scale;
    initial.sigma_min = p.personal_space.sigma_min;
    initial.side_ratio = p.personal_space.side_ratio;
    initial.rear_ratio = p.personal_space.rear_ratio;
    initial.body_radius = p.personal_space.body_radius;
    initial.keep_time = p.keep_time;
    server_->updateConfig(initial);
    server_->setCallback([this](SocialLayerConfig& c, uint32_t) { onReconfigure(c); });
  }

private:
  void onReconfigure(SocialLayerConfig& c)
  {
    core::SocialLayerParams p;
    p.personal_space.amplitude = c.amplitude;
    p.personal_space.cutoff = c.cutoff;
    p.personal_space.sigma_static = c.sigma_static;
    p.personal_space.static_speed_threshold = c.static_speed_threshold;
    p.personal_space.velocity_scale = c.velocity_scale;
    p.personal_space.sigma_min = c.sigma_min;
    p.personal_space.side_ratio = c.side_ratio;
    p.personal_space.rear_ratio = c.rear_ratio;
    p.personal_space.body_radius = c.body_radius;
    p.keep_time = c.keep_time;
    try
    {
      core_->setParams(p);
      core_->setEnabled(c.enabled);
    }
    catch (const std::invalid_argument& e)
    {
      ROS_ERROR("%s: reconfigure refused: %s", name_.c_str(), e.what());
    }
  }

  void onPeople(const human_tracker::People::ConstPtr& msg)
  {
    geometry_msgs::TransformStamped t;
    try
    {
      t = context_.tf->lookupTransform(context_.global_frame, msg->header.frame_id, msg->header.stamp,
                                       ros::Duration(0.05));
    }
    catch (const tf2::TransformException& e)
    {
      try
      {
        t = context_.tf->lookupTransform(context_.global_frame, msg->header.frame_id, ros::Time(0));
        ROS_WARN_THROTTLE(5.0, "%s: no transform %s -> %s at the people stamp (%s); using the latest one",
                          name_.c_str(), msg->header.frame_id.c_str(), context_.global_frame.c_str(), e.what());
      }
      catch (const tf2::TransformException& e2)
      {
        ROS_WARN_THROTTLE(2.0, "%s: dropping %zu people: no transform %s -> %s: %s", name_.c_str(),
                          msg->people.size(), msg->header.frame_id.c_str(), context_.global_frame.c_str(), e2.what());
        return;
      }
    }
    const core::PeopleUpdate u = core_->setPeople(toPersonStates(*msg, t), msg->header.stamp.toSec());
    if (u.skipped_non_finite > 0)
      ROS_WARN_THROTTLE(2.0, "%s: skipped %zu people with NaN/inf position or velocity", name_.c_str(),
                        u.skipped_non_finite);
  }

  void beforeUpdate(double) override
  {
    const std::string why = core_->lastExpiryReason();
    if (!why.empty())
      ROS_WARN_THROTTLE(5.0, "%s: people dropped: %s", name_.c_str(), why.c_str());
  }

  std::shared_ptr<core::SocialLayer> core_;
  ros::Subscriber sub_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<SocialLayerConfig>> server_;
};

}  // namespace social_layer

PLUGINLIB_EXPORT_CLASS(social_layer::SocialLayer, social_layer::Layer)
