#include "dwa_social/critics/clearance.h"

namespace dwa_social
{
namespace critics
{
core::CriticScore ClearanceCritic::score(const core::Trajectory&, const core::FootprintStats& stats) const
{
  return core::CriticScore::value(stats.min_clearance);
}

}  // namespace critics
}  // namespace dwa_social
