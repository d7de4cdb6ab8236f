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
                            double look_ahead)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < traj.poses.size(); ++k)
    best = std::min(best, nearestAt(traj.poses[k], traj.dt * static_cast<double>(k), people, horizon));
  if (traj.poses.empty() || !(traj.dt > 0.0))
    return best;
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
