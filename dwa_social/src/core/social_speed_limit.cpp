#include "dwa_social/core/social_speed_limit.h"

#include <algorithm>
#include <cmath>

#include "dwa_social/core/validation.h"

namespace dwa_social
{
namespace core
{
void SocialSpeedLimitParams::validate() const
{
  requireParam(slow_distance >= 0.0 && slow_distance <= 20.0, "people_slow_distance", slow_distance,
               "in [0, 20] (m, 0 = off)");
  requireParam(slow_speed >= 0.0, "people_slow_speed", slow_speed, ">= 0 (m/s)");
}

double socialSpeedLimit(const Pose2& robot, const std::vector<PredictedPerson>& people, double contact_distance,
                        double max_vel_x, const SocialSpeedLimitParams& params)
{
  if (params.slow_distance <= 0.0 || params.slow_speed >= max_vel_x)
    return max_vel_x;
  const double c = std::cos(robot.theta), s = std::sin(robot.theta);
  double nearest = params.slow_distance;
  for (const PredictedPerson& p : people)
  {
    if (!p.state.finite() || !std::isfinite(p.age))
      continue;
    const social_layer::core::PersonState now = extrapolate(p.state, std::max(0.0, p.age));
    const double dx = now.x - robot.x, dy = now.y - robot.y;
    if (dx * c + dy * s < -contact_distance)
      continue;  // behind the robot
    nearest = std::min(nearest, std::hypot(dx, dy));
  }
  // Fraction of the way from contact (0) to slow_distance (1); a slow_distance within the contact
  // distance makes the limit a step at slow_distance.
  const double span = params.slow_distance - contact_distance;
  double f = nearest < params.slow_distance ? 0.0 : 1.0;
  if (span > 1e-9)
    f = std::clamp((nearest - contact_distance) / span, 0.0, 1.0);
  return std::min(max_vel_x, params.slow_speed + f * (max_vel_x - params.slow_speed));
}

}  // namespace core
}  // namespace dwa_social
