#include "dwa_social/critics/social_cost.h"

namespace dwa_social
{
namespace critics
{
core::CriticScore SocialCostCritic::score(const core::Trajectory&, const core::FootprintStats& stats) const
{
  return core::CriticScore::value(stats.social_cost);
}

}  // namespace critics
}  // namespace dwa_social
