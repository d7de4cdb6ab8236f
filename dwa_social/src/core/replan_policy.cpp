#include "dwa_social/core/replan_policy.h"

#include <algorithm>
#include <cmath>

#include "dwa_social/core/validation.h"

namespace dwa_social
{
namespace core
{
void ReplanPolicy::validate() const
{
  requireParam(hysteresis >= 0.0 && hysteresis < 1.0, "replan_hysteresis", hysteresis, "in [0, 1) (fraction)");
}

bool ReplanPolicy::adoptNew(double current_cost, double new_cost, double lower_bound) const
{
  if (!std::isfinite(new_cost))
    return false;  // not a usable plan
  if (std::isnan(current_cost) || current_cost < 0.0 || std::isinf(current_cost))
    return true;  // no plan, or the followed one is blocked
  const double bound = std::isfinite(lower_bound) && lower_bound > 0.0 ? std::min(lower_bound, current_cost) : 0.0;
  return current_cost - new_cost > hysteresis * (current_cost - bound);
}

}  // namespace core
}  // namespace dwa_social
