#include "dwa_social/ros/plan_transform.h"

#include <cmath>

#include <tf2/exceptions.h>
#include <tf2/utils.h>

namespace dwa_social
{
namespace ros_glue
{
core::Pose2 toPose2(const geometry_msgs::Pose& pose)
{
  return core::Pose2{ pose.position.x, pose.position.y, tf2::getYaw(pose.orientation) };
}

core::Pose2 transformPose(const geometry_msgs::TransformStamped& t, const core::Pose2& p)
{
  const double yaw = tf2::getYaw(t.transform.rotation), c = std::cos(yaw), s = std::sin(yaw);
  return core::Pose2{ t.transform.translation.x + c * p.x - s * p.y, t.transform.translation.y + s * p.x + c * p.y,
                      p.theta + yaw };
}

core::Path2 transformPath(const geometry_msgs::TransformStamped& t, const core::Path2& path)
{
  const double yaw = tf2::getYaw(t.transform.rotation), c = std::cos(yaw), s = std::sin(yaw);
  const double tx = t.transform.translation.x, ty = t.transform.translation.y;
  core::Path2 out;
  out.reserve(path.size());
  for (const auto& p : path)
    out.push_back(social_layer::core::Point2{ tx + c * p.x - s * p.y, ty + s * p.x + c * p.y });
  return out;
}

core::Path2 toPath2(const std::vector<geometry_msgs::PoseStamped>& plan)
{
  core::Path2 out;
  out.reserve(plan.size());
  for (const auto& p : plan)
    out.push_back(social_layer::core::Point2{ p.pose.position.x, p.pose.position.y });
  return out;
}

bool planInFrame(const tf2_ros::BufferInterface& tf, const std::string& target_frame, const std::string& plan_frame,
                 const core::Path2& path, const core::Pose2& goal, const ros::Duration& timeout, core::Path2& path_out,
                 core::Pose2& goal_out, std::string& reason)
{
  geometry_msgs::TransformStamped t;
  try
  {
    t = tf.lookupTransform(target_frame, plan_frame, ros::Time(0), timeout);
  }
  catch (const tf2::TransformException& e)
  {
    reason = "no transform from '" + plan_frame + "' to '" + target_frame + "': " + e.what();
    return false;
  }
  path_out = transformPath(t, path);
  goal_out = transformPose(t, goal);
  return true;
}

}  // namespace ros_glue
}  // namespace dwa_social
