// Velocity (Fox et al.): the forward speed v of the trajectory (m/s, reversing counts as 0). Higher is
// better.
#pragma once

#include "dwa_social/core/critic.h"

namespace dwa_social
{
namespace critics
{
class VelocityCritic : public core::Critic
{
public:
  explicit VelocityCritic(double weight) : Critic("velocity", weight) {}
  bool isCost() const override { return false; }
  core::CriticScore score(const core::Trajectory& traj, const core::FootprintStats& stats) const override;
};

}  // namespace critics
}  // namespace dwa_social
