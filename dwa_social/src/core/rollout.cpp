#include "dwa_social/core/rollout.h"

#include <algorithm>
#include <cmath>

#include "dwa_social/core/validation.h"

namespace dwa_social
{
namespace core
{
void RolloutParams::validate() const
{
  requireParam(sim_time > 0.0 && sim_time <= 30.0, "sim_time", sim_time, "in (0, 30] (s)");
  requireParam(sim_granularity > 0.0, "sim_granularity", sim_granularity, "> 0 (m)");
  requireParam(angular_sim_granularity > 0.0, "angular_sim_granularity", angular_sim_granularity, "> 0 (rad)");
  requireParam(time_granularity >= 0.0 && std::isfinite(time_granularity), "time_granularity", time_granularity,
               ">= 0 (s)");
}

int rolloutSteps(double v, double w, const RolloutParams& params)
{
  const double by_dist = std::ceil(std::fabs(v) * params.sim_time / params.sim_granularity);
  const double by_angle = std::ceil(std::fabs(w) * params.sim_time / params.angular_sim_granularity);
  const double by_time =
      params.time_granularity > 0.0 ? std::ceil(params.sim_time / params.time_granularity - 1e-9) : 1.0;
  const double steps = std::max({ 1.0, by_dist, by_angle, by_time });
  return static_cast<int>(std::min(steps, 10000.0));
}

void rollout(const Pose2& start, double v, double w, const RolloutParams& params, Trajectory& out)
{
  const int steps = rolloutSteps(v, w, params);
  out.v = v;
  out.w = w;
  out.dt = params.sim_time / steps;
  out.poses.resize(static_cast<std::size_t>(steps) + 1);
  Pose2 p = start;
  out.poses[0] = p;
  for (int k = 1; k <= steps; ++k)
  {
    p = extendPose(p, v, w, out.dt, 1);
    out.poses[static_cast<std::size_t>(k)] = p;
  }
}

Pose2 extendPose(const Pose2& p, double v, double w, double dt, int steps)
{
  Pose2 q = p;
  for (int k = 0; k < steps; ++k)
  {
    q.x += v * dt * std::cos(q.theta);
    q.y += v * dt * std::sin(q.theta);
    q.theta += w * dt;
  }
  return q;
}

}  // namespace core
}  // namespace dwa_social
