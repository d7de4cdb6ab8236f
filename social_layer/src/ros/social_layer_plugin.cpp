// social_layer::SocialLayer plugin: glue between human_tracker/People and the core social layer.
// Subscribes `people_topic`, brings people into the costmap frame (peopleInFrame: TF at the message
// stamp, latest transform as a fallback, NaN skipped) and serves dynamic_reconfigure (SocialLayerReconfigure).
// Warnings are throttled per problem kind and per layer instance (core::ProblemCounter), with counts.
#include <memory>
#include <mutex>

#include <human_tracker/People.h>
#include <pluginlib/class_list_macros.hpp>

#include "social_layer/core/problem_counter.h"
#include "social_layer/core/social_layer.h"
#include "social_layer/ros/layer_plugin.h"
#include "social_layer/ros/parameters.h"
#include "social_layer/ros/people_conversion.h"
#include "social_layer/ros/social_layer_reconfigure.h"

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
                             "body_radius", "max_person_range", "max_person_speed", "draw_moving_people" },
                      {});
    const core::SocialLayerParams p = loadSocialLayerParams(nh_);
    people_problems_ = std::make_unique<PeopleProblems>(name_);
    core_ = std::make_shared<core::SocialLayer>(p, [] { return ros::Time::now().toSec(); });
    core_->setEnabled(params::getBool(nh_, "enabled", true));
    const std::string topic = params::getTopic(nh_, "people_topic", "people");
    sub_ = context_.costmap_nh.subscribe(topic, 5, &SocialLayer::onPeople, this);
    ROS_INFO("%s: personal space of people on %s (keep_time %.2f s)", name_.c_str(),
             context_.costmap_nh.resolveName(topic).c_str(), p.keep_time);

    reconfigure_ = std::make_unique<SocialLayerReconfigure>(
        nh_, p, core_->enabled(), name_, [this](const core::SocialLayerParams& q, bool enabled) {
          core_->setParams(q);
          core_->setEnabled(enabled);
        });
  }

private:
  void onPeople(const human_tracker::People::ConstPtr& msg)
  {
    const PeopleInFrame in = peopleInFrame(*context_.tf, *msg, context_.global_frame, ros::Time::now());
    people_problems_->report(in, context_.global_frame);
    if (!in.ok())
      return;
    const core::PeopleUpdate u = core_->setPeople(in.people, in.stamp.toSec());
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
  std::unique_ptr<PeopleProblems> people_problems_;  // TF fallback, dropped and non-finite people
  std::size_t reported_too_far_ = 0;  // only beforeUpdate (under the host's costmap mutex)
  std::unique_ptr<SocialLayerReconfigure> reconfigure_;
};

}  // namespace social_layer

PLUGINLIB_EXPORT_CLASS(social_layer::SocialLayer, social_layer::Layer)
