// Strict ROS parameter reading: a parameter of the wrong type, an out-of-range value or an unknown key
// is an error naming the full parameter name (std::invalid_argument), never a silent default.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <ros/ros.h>

namespace social_layer
{
namespace params
{
double getDouble(const ros::NodeHandle& nh, const std::string& key, double default_value);
int getInt(const ros::NodeHandle& nh, const std::string& key, int default_value);
bool getBool(const ros::NodeHandle& nh, const std::string& key, bool default_value);
std::string getString(const ros::NodeHandle& nh, const std::string& key, const std::string& default_value);
//! A topic name: an empty string or an invalid graph resource name is refused (an empty topic would
//! resolve to the namespace itself, silently subscribing to the wrong topic).
std::string getTopic(const ros::NodeHandle& nh, const std::string& key, const std::string& default_value);

//! Keys directly under nh's namespace that are neither in `known` nor in `ignored` are refused
//! (std::invalid_argument naming them); keys in `ignored` (costmap_2d parameters this host does not
//! use) get one warning each.
void checkKeys(const ros::NodeHandle& nh, const std::set<std::string>& known, const std::set<std::string>& ignored);

//! "Full name must ...": the message text for a bad value.
std::string fullName(const ros::NodeHandle& nh, const std::string& key);

}  // namespace params
}  // namespace social_layer
