// Heading (Fox et al.): 180 deg - theta_g, theta_g = angle between the robot's direction at the
// predicted pose (end of the trajectory) and the direction from there to the target. The target is a
// carrot carrot_distance along the global plan, or the goal when there is no plan or it is nearer; with
// line_of_sight, the farthest point up to there that the robot can drive to in a straight line
// (visible_carrot.h). Raw value in [0, pi] rad, higher is better.
//
// With max_angle > 0 (heading/max_angle, rad) it also rejects a forward trajectory (v > 0) whose end
// pose faces farther than max_angle from the route's direction (robot -> target, seen from the robot at
// the cycle start, so a near goal passed beside or overshot is no turn away) and farther than the robot
// faces now; nothing within 0.05 m of the target. Why: a DWA whose velocity term rewards
// speed in any direction otherwise answers a costly way ahead (a walker's personal space sweeping
// over the robot, a wall beside an oncoming person) by driving a circle at full speed, turning its back
// on the route and looping through the personal space it flees (generated head-on, crossing and crowd
// worlds). Turning in place, reversing and any arc that brings the heading back toward the target are
// never rejected, so the robot can still step aside, stop, or turn back to its route from any heading.
// The planner's evasion (evasion.h) may still take such a trajectory: a constant-turn rollout of
// sim_time overstates a swerve, and getting out of a fast walker's way comes first.
#pragma once

#include "dwa_social/core/critic.h"

namespace dwa_social
{
namespace critics
{
class HeadingCritic : public core::Critic
{
public:
  static constexpr const char* kRejectReason =
      "a forward trajectory turns farther from the route's direction than heading/max_angle and than the "
      "robot faces now (rad, its end's angle)";

  HeadingCritic(double weight, double carrot_distance, bool line_of_sight = false, double max_angle = 0.0);
  void setCarrotDistance(double d) { carrot_distance_ = d; }
  void setLineOfSight(bool on) { line_of_sight_ = on; }
  //! rad, 0 = no rejection.
  void setMaxAngle(double a) { max_angle_ = a; }
  bool isCost() const override { return false; }
  void prepare(const core::CriticContext& ctx) override;
  core::CriticScore score(const core::Trajectory& traj, const core::FootprintStats& stats) const override;
  //! Target of this cycle (m, local costmap frame).
  const social_layer::core::Point2& target() const { return target_; }

private:
  double carrot_distance_;
  bool line_of_sight_;
  double max_angle_;
  social_layer::core::Point2 target_;
  double route_bearing_ = 0.0;  // rad, direction robot -> target at the cycle start
  double robot_angle_ = 0.0;  // rad, the robot's heading against it
  bool route_defined_ = false;  // the target is farther than 0.05 m
};

}  // namespace critics
}  // namespace dwa_social
