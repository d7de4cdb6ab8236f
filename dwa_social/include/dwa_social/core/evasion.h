// Evasion: getting out of the way of a person who will walk into the robot.
//
// The predicted_social critic refuses every trajectory that comes within body_radius + margin of a
// person predicted with constant velocity, but never refuses standing still: with a walker on a
// collision course (an inattentive walker catching up from behind, or one heading straight at the
// robot in a crowd) every moving trajectory is refused, the robot stops in the walker's line - and is
// walked into (dev suite: all three overtaken worlds, contacts in crowd_hall; none of them the robot's
// fault by the suite's rule, all of them failed episodes). When standing still would let a predicted
// person come within that distance, the planner instead takes, among the trajectories refused by
// nothing but predicted_social or heading/max_angle (never one that touches an obstacle, is inadmissible
// or reverses against the oscillation guard), the one that keeps the largest predicted distance to everybody -
// if it keeps clearly more than standing still. People who yield get the same room as before: a person
// predicted to stop short of the robot does not trigger it. Opt-in (PlannerParams): with
// evasion_reverse_speed > 0 the reversing part of V_d is rolled out too (footprint and V_a checked as
// for any trajectory) and may win the same comparison; evasion_time_step samples the predicted distances
// between rollout poses, which a standing rollout (one pose at sim_time) otherwise skips.
#pragma once

#include <vector>

#include "dwa_social/core/people_prediction.h"
#include "dwa_social/core/trajectory.h"

namespace dwa_social
{
namespace core
{
//! Smallest centre distance (m) between the trajectory's poses (pose k at k dt s) and every person
//! extrapolated to that time (age + k dt <= horizon); +inf when nothing is in range of the horizon.
//! `max_time_step` (s) > 0: poses farther apart in time (a standing or slow rollout without
//! time_granularity) are interpolated at least that often, so a walker crossing through a standing robot
//! between two poses is not missed; 0 = the poses only.
//! `look_ahead` (s): past its last pose the trajectory goes on straight at its speed v, every dt, until
//! this time (the robot keeps going; a walker closing from behind at 1 m/s more than the robot is seen
//! 3 s before contact instead of the rollout's 1.7 s, early enough to step aside); 0 = the poses only.
double minPredictedDistance(const Trajectory& traj, const std::vector<PredictedPerson>& people, double horizon,
                            double look_ahead = 0.0, double max_time_step = 0.0);

//! The same for a robot standing at `pose` for `duration` s sampled every `dt` s.
double minPredictedDistanceStanding(const Pose2& pose, double duration, double dt,
                                    const std::vector<PredictedPerson>& people, double horizon);

}  // namespace core
}  // namespace dwa_social
