#include "dwa_social/core/evasion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dwa_social
{
namespace core
{
namespace
{
double nearestAt(const Pose2& q, double t, const std::vector<PredictedPerson>& people, double horizon)
{
  double best = std::numeric_limits<double>::infinity();
  for (const PredictedPerson& p : people)
  {
    const double te = std::max(0.0, p.age) + t;
    if (te > horizon || !p.state.finite())
      continue;
    const social_layer::core::PersonState at = extrapolate(p.state, te);
    best = std::min(best, std::hypot(at.x - q.x, at.y - q.y));
  }
  return best;
}
}  // namespace

double minPredictedDistance(const Trajectory& traj, const std::vector<PredictedPerson>& people, double horizon,
                            double look_ahead, double max_time_step)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < traj.poses.size(); ++k)
    best = std::min(best, nearestAt(traj.poses[k], traj.dt * static_cast<double>(k), people, horizon));
  if (traj.poses.empty() || !(traj.dt > 0.0))
    return best;
  // Between poses farther apart in time than max_time_step (a slow or standing rollout without
  // time_granularity), the robot moves little but a walker moves far: also sample there, interpolating.
  if (max_time_step > 0.0 && traj.dt > max_time_step)
  {
    const int sub = static_cast<int>(std::ceil(traj.dt / max_time_step - 1e-9));
    for (std::size_t k = 0; k + 1 < traj.poses.size(); ++k)
      for (int j = 1; j < sub; ++j)
      {
        const double f = static_cast<double>(j) / static_cast<double>(sub);
        const Pose2& a = traj.poses[k];
        const Pose2& b = traj.poses[k + 1];
        const Pose2 q{ a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta };
        best = std::min(best, nearestAt(q, traj.dt * (static_cast<double>(k) + f), people, horizon));
      }
  }
  const Pose2& end = traj.poses.back();
  const double t_end = traj.duration();
  const double c = std::cos(end.theta), s = std::sin(end.theta);
  const std::size_t n = traj.poses.size() - 1;
  for (std::size_t k = n + 1; traj.dt * static_cast<double>(k) <= look_ahead + 1e-9; ++k)
  {
    // the same time grid as the poses (k dt), so the horizon test sees the same times
    const double t = traj.dt * static_cast<double>(k);
    const double d = traj.v * (t - t_end);
    best = std::min(best, nearestAt(Pose2{ end.x + d * c, end.y + d * s, end.theta }, t, people, horizon));
  }
  return best;
}

double minPredictedDistanceStanding(const Pose2& pose, double duration, double dt,
                                    const std::vector<PredictedPerson>& people, double horizon)
{
  double best = std::numeric_limits<double>::infinity();
  if (!(dt > 0.0))
    return nearestAt(pose, 0.0, people, horizon);
  for (double t = 0.0; t <= duration + 1e-9; t += dt)
    best = std::min(best, nearestAt(pose, t, people, horizon));
  return best;
}

}  // namespace core
}  // namespace dwa_social
