#include "dwa_social/core/people_track.h"

#include <utility>

namespace dwa_social
{
namespace core
{
void PeopleTrack::set(std::vector<social_layer::core::PersonState> people, double stamp, double received)
{
  people_ = std::move(people);
  stamp_ = stamp;
  received_ = received;
  received_any_ = true;
}

std::vector<PredictedPerson> PeopleTrack::at(double now, double timeout, bool* too_old) const
{
  std::vector<PredictedPerson> out;
  if (too_old)
    *too_old = false;
  if (people_.empty())
    return out;
  const double a = age(now);
  if (a > timeout || a < -timeout)
  {
    if (too_old)
      *too_old = true;
    return out;
  }
  out.reserve(people_.size());
  for (const auto& p : people_)
    out.push_back(PredictedPerson{ p, a });
  return out;
}

}  // namespace core
}  // namespace dwa_social
