// Stall relaxation: the way out of the DWA's social local minimum.
//
// The social critics charge any trajectory that enters a personal space, the velocity critic pays at
// most its weight for moving: at the edge of a standing group's or person's space (the only route
// passes 1.2 m from them) every forward trajectory costs more than it earns and the robot stands
// still with an admissible, collision-free command available - forever, since nobody moves (dev suite:
// standing_group_1002 with ground-truth people, 44 s frozen until the time limit). A waiting robot that
// every trajectory is refused to (kWaitingForPeople) is a different case and is not touched.
//
// While the planner follows (kFollowing) but commands less than `stall_speed` for `stall_time`, the
// weights of the social critics (social, predicted_social, passing) are scaled by `relax_factor`,
// again after every further stall_time, down to `min_scale`; once the robot has moved
// `resume_distance` from where the relaxation began (or a new goal comes) they are restored. The hard
// limits stay: lethal bodies, predicted_social's rejection of trajectories that come within a
// person's body radius + margin, admissibility. A host may forbid relaxing (allowed(false)), e.g.
// while a person stands on the goal.
#pragma once

#include "dwa_social/core/trajectory.h"

namespace dwa_social
{
namespace core
{
struct StallRelaxationParams
{
  double stall_time = 5.0;  // s, stalled this long -> relax (again); 0 = off, >= 0
  double relax_factor = 0.5;  // scale applied per stall_time, (0, 1)
  double min_scale = 0.125;  // lowest scale, (0, 1]
  double resume_distance = 0.5;  // m, travel from the relaxation's start that restores the weights, > 0
  double stall_speed = 0.05;  // m/s, |v| below this counts as standing still, > 0
  //! @throws std::invalid_argument naming the parameter (stall_time, stall_relax_factor, ...).
  void validate() const;
};

class StallRelaxation
{
public:
  explicit StallRelaxation(const StallRelaxationParams& params = StallRelaxationParams{});
  void setParams(const StallRelaxationParams& params);

  //! One control cycle of `dt` s: `following` (a planned command, not waiting / rotating / failing),
  //! the commanded v, the robot pose. Returns the scale for the social critics' weights.
  double update(double dt, bool following, double v_cmd, const Pose2& robot);
  //! Forbid (or allow again) relaxing; forbidding restores the weights at once.
  void allow(bool allowed);
  //! A new goal: weights restored, timer cleared.
  void reset();

  double scale() const { return scale_; }
  bool relaxed() const { return scale_ < 1.0; }

private:
  StallRelaxationParams params_;
  double stalled_for_ = 0.0;  // s
  double scale_ = 1.0;
  bool allowed_ = true;
  Pose2 anchor_;  // where the relaxation began
};

}  // namespace core
}  // namespace dwa_social
