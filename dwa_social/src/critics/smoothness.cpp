#include "dwa_social/critics/smoothness.h"

#include <algorithm>
#include <cmath>

namespace dwa_social
{
namespace critics
{
SmoothnessCritic::SmoothnessCritic(double weight, double floor_w) : Critic("smoothness", weight), floor_w_(floor_w)
{
}

void SmoothnessCritic::prepare(const core::CriticContext& ctx)
{
  w_ref_ = has_command_ ? last_w_ : ctx.w;
}

void SmoothnessCritic::onCommand(const core::Pose2&, double, double w)
{
  // Keep the last turn that had a direction for up to kHoldCommands commands near zero: easing through
  // zero does not escape the reversal cost, but a robot that went straight (or stood) for a while is free
  // to turn either way again.
  if (std::fabs(w) >= kDeadband || !has_command_ || ++held_ > kHoldCommands)
  {
    last_w_ = w;
    held_ = 0;
  }
  has_command_ = true;
}

core::CriticScore SmoothnessCritic::score(const core::Trajectory& traj, const core::FootprintStats&) const
{
  if (std::fabs(w_ref_) < kDeadband)
    return core::CriticScore::value(0.0);
  return core::CriticScore::value(std::max(0.0, w_ref_ > 0.0 ? -traj.w : traj.w));
}

}  // namespace critics
}  // namespace dwa_social
