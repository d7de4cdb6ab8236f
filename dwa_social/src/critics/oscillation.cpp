#include "dwa_social/critics/oscillation.h"

#include <cmath>

namespace dwa_social
{
namespace critics
{
namespace
{
constexpr double kEpsV = 1e-3;  // m/s: below this a command has no direction
constexpr double kEpsW = 1e-3;  // rad/s
}  // namespace

OscillationCritic::OscillationCritic(double reset_dist, double reset_angle)
  : Critic("oscillation", 0.0), reset_dist_(reset_dist), reset_angle_(reset_angle)
{
}

void OscillationCritic::setResets(double reset_dist, double reset_angle)
{
  reset_dist_ = reset_dist;
  reset_angle_ = reset_angle;
}

int OscillationCritic::sign(double x, double eps)
{
  return x > eps ? 1 : (x < -eps ? -1 : 0);
}

core::CriticScore OscillationCritic::score(const core::Trajectory& traj, const core::FootprintStats&) const
{
  if (v_axis_.forbidden_sign != 0 && sign(traj.v, kEpsV) == v_axis_.forbidden_sign)
    return core::CriticScore::reject("would reverse v again before oscillation_reset_dist/angle");
  if (w_axis_.forbidden_sign != 0 && sign(traj.w, kEpsW) == w_axis_.forbidden_sign)
    return core::CriticScore::reject("would reverse w again before oscillation_reset_dist/angle");
  return core::CriticScore::value(0.0);
}

void OscillationCritic::onCommand(const core::Pose2& pose, double v, double w)
{
  if (flipped_)
  {
    const double moved = std::hypot(pose.x - flip_pose_.x, pose.y - flip_pose_.y);
    const double turned = std::fabs(std::remainder(pose.theta - flip_pose_.theta, 2.0 * M_PI));
    if (moved >= reset_dist_ || turned >= reset_angle_)
    {
      v_axis_.forbidden_sign = w_axis_.forbidden_sign = 0;
      flipped_ = false;
    }
  }
  auto update = [&](Axis& axis, int s) {
    if (s == 0)
      return;
    if (axis.last_sign != 0 && s != axis.last_sign)
    {
      axis.forbidden_sign = axis.last_sign;  // just flipped: flipping back is refused for a while
      flip_pose_ = pose;
      flipped_ = true;
    }
    axis.last_sign = s;
  };
  update(v_axis_, sign(v, kEpsV));
  update(w_axis_, sign(w, kEpsW));
}

void OscillationCritic::reset()
{
  v_axis_ = Axis();
  w_axis_ = Axis();
  flipped_ = false;
}

}  // namespace critics
}  // namespace dwa_social
