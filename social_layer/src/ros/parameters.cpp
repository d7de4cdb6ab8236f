// Strict ROS parameter reading (see parameters.h).
#include "social_layer/ros/parameters.h"

#include <stdexcept>

#include <ros/names.h>

namespace social_layer
{
namespace params
{
std::string fullName(const ros::NodeHandle& nh, const std::string& key)
{
  return nh.resolveName(key);
}

namespace
{
bool fetch(const ros::NodeHandle& nh, const std::string& key, XmlRpc::XmlRpcValue& v)
{
  return nh.hasParam(key) && nh.getParam(key, v);
}
}  // namespace

double getDouble(const ros::NodeHandle& nh, const std::string& key, double default_value)
{
  XmlRpc::XmlRpcValue v;
  if (!fetch(nh, key, v))
    return default_value;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    return static_cast<double>(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    return static_cast<int>(v);
  throw std::invalid_argument("parameter " + fullName(nh, key) + " must be a number");
}

int getInt(const ros::NodeHandle& nh, const std::string& key, int default_value)
{
  XmlRpc::XmlRpcValue v;
  if (!fetch(nh, key, v))
    return default_value;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    return static_cast<int>(v);
  throw std::invalid_argument("parameter " + fullName(nh, key) + " must be an integer");
}

bool getBool(const ros::NodeHandle& nh, const std::string& key, bool default_value)
{
  XmlRpc::XmlRpcValue v;
  if (!fetch(nh, key, v))
    return default_value;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeBoolean)
    return static_cast<bool>(v);
  throw std::invalid_argument("parameter " + fullName(nh, key) + " must be true or false");
}

std::string getString(const ros::NodeHandle& nh, const std::string& key, const std::string& default_value)
{
  XmlRpc::XmlRpcValue v;
  if (!fetch(nh, key, v))
    return default_value;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString)
    return static_cast<std::string>(v);
  throw std::invalid_argument("parameter " + fullName(nh, key) + " must be a string");
}

std::string getTopic(const ros::NodeHandle& nh, const std::string& key, const std::string& default_value)
{
  const std::string topic = getString(nh, key, default_value);
  if (topic.empty())
    throw std::invalid_argument("parameter " + fullName(nh, key) + " must not be empty (a topic name)");
  std::string error;
  if (!ros::names::validate(topic, error))
    throw std::invalid_argument("parameter " + fullName(nh, key) + " is not a valid topic name ('" + topic +
                                "'): " + error);
  return topic;
}

void checkKeys(const ros::NodeHandle& nh, const std::set<std::string>& known, const std::set<std::string>& ignored)
{
  XmlRpc::XmlRpcValue all;
  if (!nh.getParam(nh.getNamespace(), all) || all.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    return;
  std::string unknown;
  for (auto it = all.begin(); it != all.end(); ++it)
  {
    const std::string& key = it->first;
    if (known.count(key))
      continue;
    if (ignored.count(key))
    {
      ROS_WARN("%s is a costmap_2d parameter this host does not use; ignored", fullName(nh, key).c_str());
      continue;
    }
    unknown += (unknown.empty() ? "" : ", ") + fullName(nh, key);
  }
  if (!unknown.empty())
    throw std::invalid_argument("unknown parameter(s): " + unknown);
}

}  // namespace params
}  // namespace social_layer
