// Command smoothing (a first-order hold between DWA commands): what the navigator publishes between two
// control cycles.
//
// The dynamic window picks one (v, w) per control period. Held for the whole period, the base receives a
// step every 1/controller_frequency s; an acceleration-limited base answers each step with a ramp that
// starts and stops within the period, so its angular acceleration jumps between 0 and the limit and the
// angular jerk is mostly that staircase (social_eval's jerk metric, pinned by its unit test). The smoother
// publishes `substeps` commands per control period (smoothing_frequency = substeps x controller_frequency,
// nav2 velocity_smoother's parameter name) that move linearly from the last published command to the
// planner's new one, which is reached (substeps - 1) / smoothing_frequency s after the cycle: the base then
// sees a ramp across the period, not a step at its start.
//
// Every published command lies on the segment between the previous command and the new one, both chosen
// inside the dynamic window of their cycle. A stop (watchdog, goal reached, abort, waiting) is never
// smoothed: `stop()` publishes zero at once and the next ramp starts from zero. With substeps = 1 the
// planner's command is held for the period (no smoothing).
#pragma once

namespace dwa_social
{
namespace core
{
struct VelocityCommand
{
  double v = 0.0;  // m/s
  double w = 0.0;  // rad/s
};

//! Substeps per control period for smoothing_frequency / controller_frequency (Hz both).
//! @throws std::invalid_argument naming `smoothing_frequency` unless it is a whole multiple (1..20) of
//! controller_frequency.
int smoothingSubsteps(double controller_frequency, double smoothing_frequency);

class CommandSmoother
{
public:
  //! @param substeps commands per control period, >= 1 (see smoothingSubsteps).
  //! @throws std::invalid_argument naming `smoothing_frequency` when substeps < 1.
  explicit CommandSmoother(int substeps);

  int substeps() const { return substeps_; }

  //! The planner's new command: a ramp from the last published command starts. Returns false (and
  //! changes nothing) for a non-finite command.
  bool setTarget(double v, double w);
  //! The command to publish now (substep k of the ramp, k = 1..substeps; after the ramp, the target).
  VelocityCommand next();
  //! Zero at once (no ramp); the next ramp starts from rest.
  void stop();
  //! The last command next() or stop() gave.
  const VelocityCommand& last() const { return last_; }

private:
  int substeps_;
  VelocityCommand from_, target_, last_;
  int step_ = 0;  // substeps of the current ramp already given
};

}  // namespace core
}  // namespace dwa_social
