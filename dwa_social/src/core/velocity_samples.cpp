#include "dwa_social/core/velocity_samples.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace dwa_social
{
namespace core
{
namespace
{
// Index of the value nearest to x, skipping `taken` (-1: none).
int nearest(const std::vector<double>& values, double x, int taken)
{
  int best = -1;
  double best_d = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    if (static_cast<int>(i) == taken)
      continue;
    const double d = std::fabs(values[i] - x);
    if (best < 0 || d < best_d)
    {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

bool inside(const Interval& in, double x)
{
  return std::isfinite(x) && x >= in.min && x <= in.max;
}
}  // namespace

void turnRateSamples(const Interval& in, int n, double hold, std::vector<double>& out, bool anchor_zero)
{
  out.resize(static_cast<std::size_t>(std::max(n, 0)));
  if (n <= 0)
    return;
  if (n == 1 || in.max <= in.min)
  {
    for (double& v : out)
      v = in.max;
    return;
  }
  for (int k = 0; k < n; ++k)
    out[static_cast<std::size_t>(k)] = in.min + (in.max - in.min) * static_cast<double>(k) / static_cast<double>(n - 1);
  if (n < 3)
    return;
  int held = -1;
  if (inside(in, hold))
  {
    held = nearest(out, hold, -1);
    out[static_cast<std::size_t>(held)] = hold;
  }
  if (anchor_zero && inside(in, 0.0) && !(held >= 0 && hold == 0.0))
    out[static_cast<std::size_t>(nearest(out, 0.0, held))] = 0.0;
}

}  // namespace core
}  // namespace dwa_social
