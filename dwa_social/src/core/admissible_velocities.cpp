#include "dwa_social/core/admissible_velocities.h"

#include <cmath>
#include <limits>

namespace dwa_social
{
namespace core
{
Admissibility checkAdmissible(double v, double w, double dist, const KinematicLimits& limits)
{
  Admissibility a;
  if (std::isinf(dist) && dist > 0.0)
  {
    a.max_v = a.max_w = std::numeric_limits<double>::infinity();
    return a;
  }
  const double d = dist > 0.0 ? dist : 0.0;
  a.max_v = std::sqrt(2.0 * d * limits.decel_lim_x);
  a.max_w = std::sqrt(2.0 * d * limits.decel_lim_theta);
  if (std::fabs(v) > a.max_v)
  {
    a.admissible = false;
    a.reason = "cannot brake before the obstacle: |v| > sqrt(2 dist decel_lim_x)";
  }
  else if (std::fabs(w) > a.max_w)
  {
    a.admissible = false;
    a.reason = "cannot stop turning before the obstacle: |w| > sqrt(2 dist decel_lim_theta)";
  }
  return a;
}

double stoppingDistance(double v, double decel)
{
  return v * v / (2.0 * decel);
}

}  // namespace core
}  // namespace dwa_social
