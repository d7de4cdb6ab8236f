// Test support for the ROS glue: a TF buffer without a listener or a ROS master, holding the transforms a
// test sets (tf2::BufferCore behind tf2_ros::BufferInterface; lookup timeouts ignored). Used by the glue
// tests of social_layer and dwa_social.
#pragma once

#include <string>

#include <geometry_msgs/TransformStamped.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/buffer_core.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer_interface.h>

namespace social_layer
{
namespace testing
{
class FakeBuffer : public tf2_ros::BufferInterface
{
public:
  //! parent -> child: translation (x, y), rotation yaw about z, at `stamp` (s).
  void set(const std::string& parent, const std::string& child, double stamp, double x, double y, double yaw)
  {
    geometry_msgs::TransformStamped t;
    t.header.frame_id = parent;
    t.header.stamp = ros::Time(stamp);
    t.child_frame_id = child;
    t.transform.translation.x = x;
    t.transform.translation.y = y;
    tf2::Quaternion q;
    q.setRPY(0.0, 0.0, yaw);
    t.transform.rotation = tf2::toMsg(q);
    core_.setTransform(t, "test");
  }
  geometry_msgs::TransformStamped lookupTransform(const std::string& target, const std::string& source,
                                                  const ros::Time& time, const ros::Duration) const override
  {
    return core_.lookupTransform(target, source, time);
  }
  geometry_msgs::TransformStamped lookupTransform(const std::string& target, const ros::Time& target_time,
                                                  const std::string& source, const ros::Time& source_time,
                                                  const std::string& fixed, const ros::Duration) const override
  {
    return core_.lookupTransform(target, target_time, source, source_time, fixed);
  }
  bool canTransform(const std::string& target, const std::string& source, const ros::Time& time,
                    const ros::Duration, std::string* error = nullptr) const override
  {
    return core_.canTransform(target, source, time, error);
  }
  bool canTransform(const std::string& target, const ros::Time& target_time, const std::string& source,
                    const ros::Time& source_time, const std::string& fixed, const ros::Duration,
                    std::string* error = nullptr) const override
  {
    return core_.canTransform(target, target_time, source, source_time, fixed, error);
  }

private:
  tf2::BufferCore core_;
};

}  // namespace testing
}  // namespace social_layer
