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
//
// The same minimum has a moving form: among walkers whose personal spaces sweep the whole room (a
// 1.2 m/s walker's egg reaches 6 m ahead) the robot keeps moving, always away from the nearest space,
// and loops without getting closer to the goal (generated crowd_hall worlds: 22-35 m of path for a
// 12 m route until the time limit). So, with `progress_time` > 0, following a plan for progress_time
// without the goal distance (the host's measure, e.g. the length left along the global plan) falling
// `progress_distance` below its last mark also relaxes the weights one step, again after each further
// progress_time; every later progress_distance of progress undoes one step. Both forms multiply.
#pragma once

#include <limits>

#include "dwa_social/core/trajectory.h"

namespace dwa_social
{
namespace core
{
struct StallRelaxationParams
{
  double stall_time = 5.0;  // s, stalled this long -> relax (again); 0 = off, >= 0
  double relax_factor = 0.5;  // scale applied per stall_time, (0, 1)
  double min_scale = 0.03125;  // lowest scale, (0, 1] (reached after 5 halvings: 25 s of standing)
  double resume_distance = 0.5;  // m, travel from the relaxation's start that restores the weights, > 0
  double stall_speed = 0.05;  // m/s, |v| below this counts as standing still, > 0
  double progress_time = 0.0;  // s, following this long without progress_distance of progress -> relax; 0 = off
  double progress_distance = 0.5;  // m, the goal-distance decrease that counts as progress, > 0
  //! @throws std::invalid_argument naming the parameter (stall_time, stall_relax_factor, ...).
  void validate() const;
};

class StallRelaxation
{
public:
  explicit StallRelaxation(const StallRelaxationParams& params = StallRelaxationParams{});
  void setParams(const StallRelaxationParams& params);

  //! One control cycle of `dt` s: `following` (a planned command, not waiting / rotating / failing),
  //! the commanded v, the robot pose, and the robot's distance to the goal in m (NaN: unknown, no
  //! progress bookkeeping this cycle). Returns the scale for the social critics' weights.
  double update(double dt, bool following, double v_cmd, const Pose2& robot,
                double goal_distance = std::numeric_limits<double>::quiet_NaN());
  //! Forbid (or allow again) relaxing; forbidding restores the weights at once.
  void allow(bool allowed);
  //! A new goal: weights restored, timer cleared.
  void reset();

  double scale() const { return scale_; }
  bool relaxed() const { return scale_ < 1.0; }
  //! Steps the no-progress form holds now (0 = none).
  int progressSteps() const { return progress_steps_; }

private:
  StallRelaxationParams params_;
  void updateProgress(double dt, bool following, double goal_distance);
  void recompute();

  double stalled_for_ = 0.0;  // s
  double standstill_scale_ = 1.0;
  int progress_steps_ = 0;
  bool have_mark_ = false;
  double mark_ = 0.0;  // m, goal distance at the last progress
  double since_mark_ = 0.0;  // s following since then
  double scale_ = 1.0;  // standstill_scale_ x relax_factor^progress_steps_, at least min_scale
  bool allowed_ = true;
  Pose2 anchor_;  // where the relaxation began
};

}  // namespace core
}  // namespace dwa_social
