// Admissible velocities V_a (Fox et al. 1997): (v, w) is admissible when the robot can still stop
// before the first collision on its arc: v <= sqrt(2 dist(v, w) decel_lim_x) and
// |w| <= sqrt(2 dist(v, w) decel_lim_theta), dist = distance travelled along the trajectory to the
// first pose whose footprint touches a lethal or inscribed cell (infinite when there is none).
#pragma once

#include "dwa_social/core/kinematic_limits.h"

namespace dwa_social
{
namespace core
{
struct Admissibility
{
  bool admissible = true;
  double max_v = 0.0;  // m/s, sqrt(2 dist decel_lim_x) (inf when dist is inf)
  double max_w = 0.0;  // rad/s, sqrt(2 dist decel_lim_theta)
  const char* reason = "";  // why not admissible ("" when admissible)
};

//! @param dist distance (m) along the arc to the first collision, +inf when none.
Admissibility checkAdmissible(double v, double w, double dist, const KinematicLimits& limits);

//! Distance (m) needed to stop from speed v at decel (m/s^2): v^2 / (2 decel).
double stoppingDistance(double v, double decel);

}  // namespace core
}  // namespace dwa_social
