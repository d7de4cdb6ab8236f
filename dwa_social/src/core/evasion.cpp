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

double minPredictedDistance(const Trajectory& traj, const std::vector<PredictedPerson>& people, double horizon)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < traj.poses.size(); ++k)
    best = std::min(best, nearestAt(traj.poses[k], traj.dt * static_cast<double>(k), people, horizon));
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
