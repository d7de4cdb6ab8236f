#include "dwa_social/critics/velocity.h"

namespace dwa_social
{
namespace critics
{
core::CriticScore VelocityCritic::score(const core::Trajectory& traj, const core::FootprintStats&) const
{
  return core::CriticScore::value(traj.v > 0.0 ? traj.v : 0.0);
}

}  // namespace critics
}  // namespace dwa_social
