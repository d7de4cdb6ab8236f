#include "dwa_social/ros/visualization.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tf2/LinearMath/Quaternion.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

namespace dwa_social
{
namespace ros_glue
{
namespace
{
geometry_msgs::PoseStamped poseStamped(double x, double y, double yaw, const std_msgs::Header& header)
{
  geometry_msgs::PoseStamped p;
  p.header = header;
  p.pose.position.x = x;
  p.pose.position.y = y;
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  p.pose.orientation = tf2::toMsg(q);
  return p;
}
}  // namespace

nav_msgs::Path toPath(const core::Path2& path, const std_msgs::Header& header)
{
  nav_msgs::Path msg;
  msg.header = header;
  msg.poses.reserve(path.size());
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    // orientation along the path (the last vertex keeps the previous direction)
    const std::size_t a = i + 1 < path.size() ? i : (i > 0 ? i - 1 : i);
    const std::size_t b = a + 1 < path.size() ? a + 1 : a;
    const double yaw = std::atan2(path[b].y - path[a].y, path[b].x - path[a].x);
    msg.poses.push_back(poseStamped(path[i].x, path[i].y, yaw, header));
  }
  return msg;
}

nav_msgs::Path toPath(const core::Trajectory& traj, const std_msgs::Header& header)
{
  nav_msgs::Path msg;
  msg.header = header;
  msg.poses.reserve(traj.poses.size());
  for (const auto& p : traj.poses)
    msg.poses.push_back(poseStamped(p.x, p.y, p.theta, header));
  return msg;
}

visualization_msgs::MarkerArray candidateMarkers(const core::Planner& planner, const std_msgs::Header& header)
{
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.header = header;
  clear.ns = "candidates";
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  const core::ScoreTable& table = planner.table();
  const std::size_t n = std::min(planner.candidateCount(), table.candidates());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < n; ++i)
    if (!table.rejected(i))
    {
      lo = std::min(lo, table.total(i));
      hi = std::max(hi, table.total(i));
    }
  for (std::size_t i = 0; i < n; ++i)
  {
    visualization_msgs::Marker m;
    m.header = header;
    m.ns = "candidates";
    m.id = static_cast<int>(i);
    m.type = visualization_msgs::Marker::LINE_STRIP;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    const auto& traj = planner.candidates()[i];
    for (const auto& p : traj.poses)
    {
      geometry_msgs::Point q;
      q.x = p.x;
      q.y = p.y;
      m.points.push_back(q);
    }
    if (table.rejected(i))
    {
      m.scale.x = 0.005;
      m.color.r = m.color.g = m.color.b = 0.5f;
      m.color.a = 0.3f;
    }
    else
    {
      const double t = hi > lo ? (table.total(i) - lo) / (hi - lo) : 1.0;
      m.scale.x = static_cast<int>(i) == table.best() ? 0.03 : 0.01;
      m.color.r = static_cast<float>(1.0 - t);
      m.color.g = static_cast<float>(t);
      m.color.a = 0.9f;
    }
    out.markers.push_back(m);
  }
  return out;
}

namespace
{
// The breakdown of candidate `index` (layout in dwa_social/README.md); no data when it is none.
std_msgs::Float64MultiArray scoresOf(const core::Planner& planner, int index, double v, double w)
{
  std_msgs::Float64MultiArray msg;
  const core::ScoreTable& table = planner.table();
  const core::Scorer& scorer = planner.scorer();
  std::string rows;
  for (std::size_t c = 0; c < scorer.size(); ++c)
    rows += scorer.critic(c).name() + ",";
  rows += "command";
  msg.layout.dim.resize(2);
  msg.layout.dim[0].label = rows;
  msg.layout.dim[0].size = static_cast<unsigned>(scorer.size() + 1);
  msg.layout.dim[0].stride = static_cast<unsigned>(3 * (scorer.size() + 1));
  msg.layout.dim[1].label = "raw,normalised,contribution";
  msg.layout.dim[1].size = 3;
  msg.layout.dim[1].stride = 3;
  if (index < 0 || static_cast<std::size_t>(index) >= table.candidates() || table.critics() != scorer.size())
    return msg;
  const auto i = static_cast<std::size_t>(index);
  for (std::size_t c = 0; c < scorer.size(); ++c)
  {
    msg.data.push_back(table.raw(i, c));
    msg.data.push_back(table.normalised(i, c));
    msg.data.push_back(table.contribution(i, c));
  }
  msg.data.push_back(v);
  msg.data.push_back(w);
  msg.data.push_back(table.rejected(i) ? 0.0 : table.total(i));
  return msg;
}
}  // namespace

std_msgs::Float64MultiArray criticScores(const core::Planner& planner, const core::PlanResult& result)
{
  return scoresOf(planner, result.best, result.v, result.w);
}

std_msgs::Float64MultiArray runnerUpScores(const core::Planner& planner, const core::PlanResult& result)
{
  const int k = planner.table().runnerUp(result.best);
  if (k < 0 || static_cast<std::size_t>(k) >= planner.candidates().size())
    return scoresOf(planner, -1, 0.0, 0.0);
  const core::Trajectory& t = planner.candidates()[static_cast<std::size_t>(k)];
  return scoresOf(planner, k, t.v, t.w);
}

}  // namespace ros_glue
}  // namespace dwa_social
