// Heading (Fox et al.): 180 deg - theta_g, theta_g = angle between the robot's direction at the
// predicted pose (end of the trajectory) and the direction from there to the target. The target is a
// carrot carrot_distance along the global plan, or the goal when there is no plan or it is nearer; with
// line_of_sight, the farthest point up to there that the robot can drive to in a straight line
// (visible_carrot.h). Raw value in [0, pi] rad, higher is better.
#pragma once

#include "dwa_social/core/critic.h"

namespace dwa_social
{
namespace critics
{
class HeadingCritic : public core::Critic
{
public:
  HeadingCritic(double weight, double carrot_distance, bool line_of_sight = false);
  void setCarrotDistance(double d) { carrot_distance_ = d; }
  void setLineOfSight(bool on) { line_of_sight_ = on; }
  bool isCost() const override { return false; }
  void prepare(const core::CriticContext& ctx) override;
  core::CriticScore score(const core::Trajectory& traj, const core::FootprintStats& stats) const override;
  //! Target of this cycle (m, local costmap frame).
  const social_layer::core::Point2& target() const { return target_; }

private:
  double carrot_distance_;
  bool line_of_sight_;
  social_layer::core::Point2 target_;
};

}  // namespace critics
}  // namespace dwa_social
