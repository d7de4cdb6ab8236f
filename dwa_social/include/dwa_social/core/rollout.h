// Forward simulation with the paper's kinematics (constant command over the horizon):
//   x_{k+1} = x_k + v dt cos th_k,  y_{k+1} = y_k + v dt sin th_k,  th_{k+1} = th_k + w dt.
// The number of steps follows base_local_planner's granularities: enough that no step moves more than
// sim_granularity (m) or turns more than angular_sim_granularity (rad); dt = sim_time / steps.
#pragma once

#include "dwa_social/core/trajectory.h"

namespace dwa_social
{
namespace core
{
struct RolloutParams
{
  double sim_time = 1.7;  // s, horizon, > 0
  double sim_granularity = 0.025;  // m, largest translation between poses, > 0
  double angular_sim_granularity = 0.1;  // rad, largest rotation between poses, > 0
  //! s, largest time between poses (nav2 DWB's time_granularity), >= 0, 0 = off (base_local_planner's
  //! distance and angle only, the default). Without it a slow or standing trajectory has few poses
  //! (standing still: one, at sim_time), and the predicted_social critic does not see a walker predicted
  //! to pass through the robot between two of them. 0.1 s did not help on the crowd tuning worlds
  //! (seed 1 twice + seed 3, 36 episodes: 24 successes, 6 robot-caused contacts, against 27 and 4;
  //! dwa_social/README.md), so it is opt-in.
  double time_granularity = 0.0;
  //! @throws std::invalid_argument naming the parameter.
  void validate() const;
};

//! Number of integration steps for a command (>= 1).
int rolloutSteps(double v, double w, const RolloutParams& params);

//! Simulate (v, w) from `start` into `out` (its pose buffer is reused, no allocation once grown).
void rollout(const Pose2& start, double v, double w, const RolloutParams& params, Trajectory& out);

//! Continue the same arc by `steps` more steps of out.dt (used to look past the horizon for braking).
Pose2 extendPose(const Pose2& p, double v, double w, double dt, int steps);

}  // namespace core
}  // namespace dwa_social
