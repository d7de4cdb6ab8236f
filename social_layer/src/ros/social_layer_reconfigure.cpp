#include "social_layer/ros/social_layer_reconfigure.h"

#include <stdexcept>

namespace social_layer
{
SocialLayerConfig toConfig(const core::SocialLayerParams& p, bool enabled)
{
  SocialLayerConfig c = SocialLayerConfig::__getDefault__();
  c.enabled = enabled;
  c.amplitude = p.personal_space.amplitude;
  c.cutoff = p.personal_space.cutoff;
  c.sigma_static = p.personal_space.sigma_static;
  c.static_speed_threshold = p.personal_space.static_speed_threshold;
  c.velocity_scale = p.personal_space.velocity_scale;
  c.sigma_min = p.personal_space.sigma_min;
  c.side_ratio = p.personal_space.side_ratio;
  c.rear_ratio = p.personal_space.rear_ratio;
  c.body_radius = p.personal_space.body_radius;
  c.keep_time = p.keep_time;
  c.max_person_range = p.max_person_range;
  c.max_person_speed = p.max_person_speed;
  c.draw_moving_people = p.draw_moving_people;
  return c;
}

core::SocialLayerParams fromConfig(const SocialLayerConfig& c)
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
  p.draw_moving_people = c.draw_moving_people;
  return p;
}

SocialLayerReconfigure::SocialLayerReconfigure(const ros::NodeHandle& nh, const core::SocialLayerParams& initial,
                                               bool enabled, std::string host, Apply apply)
  : host_(std::move(host)), apply_(std::move(apply))
{
  server_ = std::make_unique<dynamic_reconfigure::Server<SocialLayerConfig>>(mutex_, nh);
  server_->updateConfig(toConfig(initial, enabled));
  server_->setCallback([this](SocialLayerConfig& c, uint32_t) {
    try
    {
      apply_(fromConfig(c), c.enabled);
    }
    catch (const std::invalid_argument& e)
    {
      ROS_ERROR("%s: reconfigure refused: %s", host_.c_str(), e.what());
    }
  });
}

}  // namespace social_layer
