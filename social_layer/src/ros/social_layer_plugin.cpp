// social_layer::SocialLayer plugin: glue between human_tracker/People and the core social layer.
// Subscribes `people_topic`, transforms positions and velocities into the costmap frame by TF at the
// message stamp (latest transform as a fallback, with a warning), and serves dynamic_reconfigure.
// Warnings are throttled per problem kind and per layer instance (core::ProblemCounter), with counts.
#include <memory>
#include <mutex>

#include <dynamic_reconfigure/server.h>
#include <human_tracker/People.h>
#include <pluginlib/class_list_macros.hpp>

#include "social_layer/SocialLayerConfig.h"
#include "social_layer/core/problem_counter.h"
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
                             "body_radius", "max_person_range", "max_person_speed" },
                      {});
    const core::SocialLayerParams p = loadSocialLayerParams(nh_);
    core_ = std::make_shared<core::SocialLayer>(p, [] { return ros::Time::now().toSec(); });
    core_->setEnabled(params::getBool(nh_, "enabled", true));
    const std::string topic = params::getTopic(nh_, "people_topic", "people");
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
    initial.max_person_range = p.max_person_range;
    initial.max_person_speed = p.max_person_speed;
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
    p.max_person_range = c.max_person_range;
    p.max_person_speed = c.max_person_speed;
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
        const auto r = problems_.count("tf_latest", wallNow());
        if (r.due)
          ROS_WARN("%s: no transform %s -> %s at the people stamp (%s); using the latest one (%zu times)",
                   name_.c_str(), msg->header.frame_id.c_str(), context_.global_frame.c_str(), e.what(), r.total);
      }
      catch (const tf2::TransformException& e2)
      {
        const auto r = problems_.count("tf_missing", wallNow());
        if (r.due)
          ROS_WARN("%s: dropping %zu people: no transform %s -> %s: %s (%zu messages dropped)", name_.c_str(),
                   msg->people.size(), msg->header.frame_id.c_str(), context_.global_frame.c_str(), e2.what(),
                   r.total);
        return;
      }
    }
    const core::PeopleUpdate u = core_->setPeople(toPersonStates(*msg, t), msg->header.stamp.toSec());
    if (u.skipped_non_finite > 0)
    {
      const auto r = problems_.count("non_finite", wallNow(), u.skipped_non_finite);
      if (r.due)
        ROS_WARN("%s: skipped %zu people with NaN/inf position or velocity (%zu since the last warning, %zu in all)",
                 name_.c_str(), u.skipped_non_finite, r.since_last, r.total);
    }
    if (u.skipped_too_fast > 0)
    {
      const auto r = problems_.count("too_fast", wallNow(), u.skipped_too_fast);
      if (r.due)
        ROS_WARN("%s: skipped %zu implausible people faster than max_person_speed %.2f m/s on %s (%zu since the "
                 "last warning, %zu in all)",
                 name_.c_str(), u.skipped_too_fast, core_->params().max_person_speed, sub_.getTopic().c_str(),
                 r.since_last, r.total);
    }
  }

  void beforeUpdate(double) override
  {
    const double now = wallNow();
    const std::string why = core_->lastExpiryReason();
    if (!why.empty() && problems_.count("expired", now).due)
      ROS_WARN("%s: people dropped: %s", name_.c_str(), why.c_str());
    // Counted by the core's updateBounds (the robot pose is known there): report the increase.
    const std::size_t too_far = core_->droppedTooFar();
    if (too_far > reported_too_far_)
    {
      const auto r = problems_.count("too_far", now, too_far - reported_too_far_);
      reported_too_far_ = too_far;
      if (r.due)
        ROS_WARN("%s: dropped implausible people farther than max_person_range %.1f m from the robot (%zu since the "
                 "last warning, %zu in all)",
                 name_.c_str(), core_->params().max_person_range, r.since_last, r.total);
    }
  }

  static double wallNow() { return ros::WallTime::now().toSec(); }

  std::shared_ptr<core::SocialLayer> core_;
  ros::Subscriber sub_;
  core::ProblemCounter problems_{ 5.0 };
  std::size_t reported_too_far_ = 0;  // only beforeUpdate (under the host's costmap mutex)
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<SocialLayerConfig>> server_;
};

}  // namespace social_layer

PLUGINLIB_EXPORT_CLASS(social_layer::SocialLayer, social_layer::Layer)
