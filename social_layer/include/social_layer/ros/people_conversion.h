// human_tracker/People -> core PersonStates in a target frame, the one conversion every host uses (the
// social layer plugin, the costmap_2d adapter, the navigator, the nav_core adapter): TF at the message
// stamp, the latest transform as a fallback, NaN/inf people skipped and counted; PeopleProblems logs what
// went wrong, throttled per problem kind and per host instance. An empty frame_id means the target frame,
// a zero stamp "now".
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <human_tracker/People.h>
#include <ros/ros.h>
#include <tf2_ros/buffer_interface.h>

#include "social_layer/core/personal_space.h"
#include "social_layer/core/problem_counter.h"
#include "social_layer/core/social_layer.h"

namespace social_layer
{
//! Every person of `people` through `people_to_target` (position by the full transform, velocity by its
//! rotation), non-finite ones included.
std::vector<core::PersonState> toPersonStates(const human_tracker::People& people,
                                              const geometry_msgs::TransformStamped& people_to_target);

//! One People message brought into a target frame.
struct PeopleInFrame
{
  enum class Transform
  {
    kAtStamp,  // TF at the message stamp
    kLatest,  // no TF at the stamp (error says why): the latest one
    kNone,  // no TF at all (error): people dropped
  };
  Transform transform = Transform::kNone;
  std::vector<core::PersonState> people;  // finite people, target frame (empty with kNone)
  std::size_t received = 0;  // people in the message
  std::size_t skipped_non_finite = 0;  // NaN/inf position or velocity (before or after the transform)
  ros::Time stamp;  // the message stamp (`now` when it was zero)
  std::string frame;  // the message frame (the target frame when it was empty)
  std::string error;  // TF error (kLatest: of the stamped lookup; kNone: of the latest one)
  bool ok() const { return transform != Transform::kNone; }
};

//! `msg` in `target_frame`: lookup at the stamp waiting up to `timeout`, else the latest transform.
PeopleInFrame peopleInFrame(const tf2_ros::BufferInterface& tf, const human_tracker::People& msg,
                            const std::string& target_frame, const ros::Time& now,
                            const ros::Duration& timeout = ros::Duration(0.05));

//! Throttled warnings about PeopleInFrame results of one host instance ("<host>: ..."), each with counts.
class PeopleProblems
{
public:
  explicit PeopleProblems(std::string host, double period = 5.0) : host_(std::move(host)), counter_(period) {}
  //! Warn about a latest-transform fallback, dropped messages and skipped non-finite people (wall clock).
  void report(const PeopleInFrame& in, const std::string& target_frame);
  std::size_t total(const std::string& kind) const { return counter_.total(kind); }

private:
  std::string host_;
  core::ProblemCounter counter_;
};

//! Social-layer parameters from a parameter namespace (the YAML keys, validated).
//! @throws std::invalid_argument naming the bad parameter.
core::SocialLayerParams loadSocialLayerParams(const ros::NodeHandle& nh);

}  // namespace social_layer
