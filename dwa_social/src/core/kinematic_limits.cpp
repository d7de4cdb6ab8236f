#include "dwa_social/core/kinematic_limits.h"

#include "dwa_social/core/validation.h"

namespace dwa_social
{
namespace core
{
void KinematicLimits::validate() const
{
  requireParam(max_vel_x > 0.0, "max_vel_x", max_vel_x, "> 0 (m/s)");
  requireParam(min_vel_x <= max_vel_x, "min_vel_x", min_vel_x, "<= max_vel_x (m/s)");
  requireParam(max_vel_theta > 0.0, "max_vel_theta", max_vel_theta, "> 0 (rad/s)");
  requireParam(acc_lim_x > 0.0, "acc_lim_x", acc_lim_x, "> 0 (m/s^2)");
  requireParam(acc_lim_theta > 0.0, "acc_lim_theta", acc_lim_theta, "> 0 (rad/s^2)");
  requireParam(decel_lim_x > 0.0, "decel_lim_x", decel_lim_x, "> 0 (m/s^2)");
  requireParam(decel_lim_theta > 0.0, "decel_lim_theta", decel_lim_theta, "> 0 (rad/s^2)");
}

}  // namespace core
}  // namespace dwa_social
