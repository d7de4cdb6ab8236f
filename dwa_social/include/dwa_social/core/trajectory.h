// A simulated trajectory: the constant command (v, w) and the poses it visits, one every dt.
#pragma once

#include <vector>

namespace dwa_social
{
namespace core
{
struct Pose2
{
  double x = 0.0;  // m
  double y = 0.0;  // m
  double theta = 0.0;  // rad
};

struct Trajectory
{
  double v = 0.0;  // m/s
  double w = 0.0;  // rad/s
  double dt = 0.0;  // s between consecutive poses
  std::vector<Pose2> poses;  // poses[0] is the start pose; poses.back() the predicted pose
  //! Arc length (m) travelled from poses[0] to poses[k]: |v| k dt.
  double arcLength(std::size_t k) const { return (v < 0 ? -v : v) * dt * static_cast<double>(k); }
  double duration() const { return poses.empty() ? 0.0 : dt * static_cast<double>(poses.size() - 1); }
};

}  // namespace core
}  // namespace dwa_social
