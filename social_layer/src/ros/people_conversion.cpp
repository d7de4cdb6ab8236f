// People message conversion and social-layer parameters (see people_conversion.h).
#include "social_layer/ros/people_conversion.h"

#include <stdexcept>

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include "social_layer/ros/parameters.h"

namespace social_layer
{
std::vector<core::PersonState> toPersonStates(const human_tracker::People& people,
                                              const geometry_msgs::TransformStamped& people_to_costmap)
{
  tf2::Transform t;
  tf2::fromMsg(people_to_costmap.transform, t);
  const tf2::Matrix3x3 rot(t.getRotation());
  std::vector<core::PersonState> out;
  out.reserve(people.people.size());
  for (const auto& p : people.people)
  {
    const tf2::Vector3 pos = t * tf2::Vector3(p.position.x, p.position.y, p.position.z);
    const tf2::Vector3 vel = rot * tf2::Vector3(p.velocity.x, p.velocity.y, p.velocity.z);
    out.push_back(core::PersonState{ pos.x(), pos.y(), vel.x(), vel.y() });
  }
  return out;
}

core::SocialLayerParams loadSocialLayerParams(const ros::NodeHandle& nh)
{
  using params::getDouble;
  core::SocialLayerParams p;
  core::PersonalSpaceParams& s = p.personal_space;
  s.amplitude = getDouble(nh, "amplitude", s.amplitude);
  s.cutoff = getDouble(nh, "cutoff", s.cutoff);
  s.sigma_static = getDouble(nh, "sigma_static", s.sigma_static);
  s.static_speed_threshold = getDouble(nh, "static_speed_threshold", s.static_speed_threshold);
  s.velocity_scale = getDouble(nh, "velocity_scale", s.velocity_scale);
  s.sigma_min = getDouble(nh, "sigma_min", s.sigma_min);
  s.side_ratio = getDouble(nh, "side_ratio", s.side_ratio);
  s.rear_ratio = getDouble(nh, "rear_ratio", s.rear_ratio);
  s.body_radius = getDouble(nh, "body_radius", s.body_radius);
  p.keep_time = getDouble(nh, "keep_time", p.keep_time);
  p.max_person_range = getDouble(nh, "max_person_range", p.max_person_range);
  p.max_person_speed = getDouble(nh, "max_person_speed", p.max_person_speed);
  try
  {
    p.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument("parameter " + nh.getNamespace() + "/" + e.what());
  }
  return p;
}

}  // namespace social_layer
