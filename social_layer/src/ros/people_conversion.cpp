// People message conversion and social-layer parameters (see people_conversion.h).
#include "social_layer/ros/people_conversion.h"

#include <stdexcept>

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/exceptions.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include "social_layer/ros/parameters.h"

namespace social_layer
{
std::vector<core::PersonState> toPersonStates(const human_tracker::People& people,
                                              const geometry_msgs::TransformStamped& people_to_target)
{
  tf2::Transform t;
  tf2::fromMsg(people_to_target.transform, t);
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

PeopleInFrame peopleInFrame(const tf2_ros::BufferInterface& tf, const human_tracker::People& msg,
                            const std::string& target_frame, const ros::Time& now, const ros::Duration& timeout)
{
  PeopleInFrame out;
  out.received = msg.people.size();
  out.stamp = msg.header.stamp.isZero() ? now : msg.header.stamp;
  out.frame = msg.header.frame_id.empty() ? target_frame : msg.header.frame_id;
  geometry_msgs::TransformStamped t;
  try
  {
    t = tf.lookupTransform(target_frame, out.frame, out.stamp, timeout);
    out.transform = PeopleInFrame::Transform::kAtStamp;
  }
  catch (const tf2::TransformException& e)
  {
    out.error = e.what();
    try
    {
      t = tf.lookupTransform(target_frame, out.frame, ros::Time(0), ros::Duration(0.0));
      out.transform = PeopleInFrame::Transform::kLatest;
    }
    catch (const tf2::TransformException& e2)
    {
      out.error = e2.what();
      out.transform = PeopleInFrame::Transform::kNone;
      return out;
    }
  }
  std::vector<core::PersonState> all = toPersonStates(msg, t);
  out.people.reserve(all.size());
  for (const core::PersonState& p : all)
  {
    if (p.finite())
      out.people.push_back(p);
    else
      ++out.skipped_non_finite;
  }
  return out;
}

void PeopleProblems::report(const PeopleInFrame& in, const std::string& target_frame)
{
  const double now = ros::WallTime::now().toSec();
  if (in.transform == PeopleInFrame::Transform::kLatest)
  {
    const auto r = counter_.count("tf_latest", now);
    if (r.due)
      ROS_WARN("%s: no transform %s -> %s at the people stamp (%s); using the latest one (%zu times)", host_.c_str(),
               in.frame.c_str(), target_frame.c_str(), in.error.c_str(), r.total);
  }
  else if (in.transform == PeopleInFrame::Transform::kNone)
  {
    const auto r = counter_.count("tf_missing", now);
    if (r.due)
      ROS_WARN("%s: dropping %zu people: no transform %s -> %s: %s (%zu messages dropped)", host_.c_str(), in.received,
               in.frame.c_str(), target_frame.c_str(), in.error.c_str(), r.total);
  }
  if (in.skipped_non_finite > 0)
  {
    const auto r = counter_.count("non_finite", now, in.skipped_non_finite);
    if (r.due)
      ROS_WARN("%s: skipped %zu people with NaN/inf position or velocity (%zu since the last warning, %zu in all)",
               host_.c_str(), in.skipped_non_finite, r.since_last, r.total);
  }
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
  p.draw_moving_people = params::getBool(nh, "draw_moving_people", p.draw_moving_people);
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
