// human_tracker/People -> core PersonStates in the costmap frame (position by the full transform,
// velocity by its rotation). Shared by the project's social layer plugin and the costmap_2d adapter.
#pragma once

#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <human_tracker/People.h>
#include <ros/ros.h>

#include "social_layer/core/personal_space.h"
#include "social_layer/core/social_layer.h"

namespace social_layer
{
std::vector<core::PersonState> toPersonStates(const human_tracker::People& people,
                                              const geometry_msgs::TransformStamped& people_to_costmap);

//! Social-layer parameters from a parameter namespace (the YAML keys, validated).
//! @throws std::invalid_argument naming the bad parameter.
core::SocialLayerParams loadSocialLayerParams(const ros::NodeHandle& nh);

}  // namespace social_layer
