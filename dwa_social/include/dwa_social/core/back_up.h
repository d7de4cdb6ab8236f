// Back-up recovery: the way out of a corner.
//
// A robot whose every forward trajectory runs into an obstacle (a jamb it reached at an angle beside a
// door, a corner between two walls) can still stand and turn in place, so the DWA keeps commanding a
// valid standstill and nothing else happens: it faces its carrot, which lies past the obstacle, and
// stands there until someone helps it (social_sim, fresh doorway worlds: doorway_31022 stood beside a
// jamb until the time limit with all 60 moving trajectories refused by the footprint; the quick suite's
// doorway_2026000 turned slowly in place in a corner for 34 s). nav2 has a BackUp behaviour for this;
// move_base none by default.
//
// The planner reports each cycle whether the robot is cornered: it follows its plan (or found nothing
// admissible), commands |v| < stall_speed, and every forward candidate (v >= stall_speed) was refused by
// an obstacle (footprint or V_a) that is not a tracked person's body (a person in the way is waited for
// or evaded, never backed away from by this). Cornered for `after` s, the robot backs up straight at
// `speed` until it has travelled `distance` (or 2 x distance / speed + 1 s passed: a wheel stuck), every
// cycle only while the reversing rollout is free of the footprint, admissible and keeps every predicted
// person beyond the rejection distance (planner.cpp); then it plans as before. At most `max_per_goal`
// back-ups per goal. This class is the timing; the checks are the planner's.
#pragma once

#include "dwa_social/core/trajectory.h"

namespace dwa_social
{
namespace core
{
struct BackUpParams
{
  double after = 0.0;  // s cornered before backing up, >= 0 (0 = off, the default: see config/navigator.yaml)
  double distance = 0.3;  // m backed up at most per back-up, > 0
  double speed = 0.1;  // m/s backing-up speed, > 0 (within the base's reverse limit)
  int max_per_goal = 3;  // back-ups per goal, >= 1
  //! @throws std::invalid_argument naming the parameter (back_up_after, back_up_distance, ...).
  void validate() const;
};

class BackUp
{
public:
  explicit BackUp(const BackUpParams& params = BackUpParams{});
  //! @throws std::invalid_argument (params.validate()); a back-up under way ends.
  void setParams(const BackUpParams& params);
  const BackUpParams& params() const { return params_; }

  //! One control cycle of `dt` s: was the robot `cornered` this cycle (the planner's verdict on its
  //! normal command), where is it. True: back up this cycle (a back-up began or goes on).
  bool update(double dt, bool cornered, const Pose2& robot);
  //! The reversing rollout was refused (something behind): the back-up under way ends.
  void stop();
  //! A new goal: no back-up, none counted.
  void reset();

  bool active() const { return active_; }
  //! Back-ups begun for this goal.
  int count() const { return count_; }
  //! m travelled since the back-up under way (or the last one) began.
  double travelled() const { return travelled_; }
  //! s cornered without a back-up so far (0 while backing up).
  double corneredFor() const { return cornered_for_; }
  //! s after which a back-up ends even if it has not travelled `distance`.
  double timeout() const { return 2.0 * params_.distance / params_.speed + 1.0; }

private:
  void end();

  BackUpParams params_;
  bool active_ = false;
  int count_ = 0;
  double cornered_for_ = 0.0;  // s
  double active_for_ = 0.0;  // s
  double travelled_ = 0.0;  // m
  Pose2 start_;
};

}  // namespace core
}  // namespace dwa_social
