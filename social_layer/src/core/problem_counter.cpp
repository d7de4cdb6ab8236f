// One throttle per problem kind (see problem_counter.h).
#include "social_layer/core/problem_counter.h"

namespace social_layer
{
namespace core
{
ProblemCounter::Report ProblemCounter::count(const std::string& kind, double now, std::size_t n)
{
  std::lock_guard<std::mutex> lock(mutex_);
  Kind& k = kinds_[kind];
  k.since_last += n;
  k.total += n;
  Report r;
  r.total = k.total;
  r.since_last = k.since_last;
  if (!k.reported || !(now - k.last_report < period_) || now < k.last_report)
  {
    r.due = true;
    k.reported = true;
    k.last_report = now;
    k.since_last = 0;
  }
  return r;
}

std::size_t ProblemCounter::total(const std::string& kind) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = kinds_.find(kind);
  return it == kinds_.end() ? 0 : it->second.total;
}

}  // namespace core
}  // namespace social_layer
