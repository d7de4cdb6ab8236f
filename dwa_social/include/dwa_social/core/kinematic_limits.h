// Kinematic limits of a differential-drive robot: the static velocity space V_s and the accelerations
// that bound the dynamic window V_d and the braking-distance admissibility V_a (Fox et al. 1997).
#pragma once

namespace dwa_social
{
namespace core
{
struct KinematicLimits
{
  double min_vel_x = 0.0;  // m/s, lowest forward speed sampled (negative allows reversing), <= max_vel_x
  double max_vel_x = 0.5;  // m/s, > 0
  double max_vel_theta = 1.0;  // rad/s, |w| <= this, > 0
  double acc_lim_x = 1.0;  // m/s^2, speed-up limit for V_d, > 0
  double acc_lim_theta = 2.0;  // rad/s^2, > 0
  double decel_lim_x = 1.0;  // m/s^2, braking for V_d and V_a, > 0
  double decel_lim_theta = 2.0;  // rad/s^2, > 0

  //! @throws std::invalid_argument naming the parameter and the allowed range.
  void validate() const;
};

}  // namespace core
}  // namespace dwa_social
