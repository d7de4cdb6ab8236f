#include "dwa_social/core/path_shortcut.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "social_layer/core/cost_values.h"

namespace dwa_social
{
namespace core
{
using social_layer::core::Point2;

double segmentCost(const social_layer::core::GridView& grid, const PathCostModel& model, const Point2& a,
                   const Point2& b)
{
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * grid.resolution))));
  const double ds = len / steps;
  double total = 0.0;
  for (int k = 1; k <= steps; ++k)
  {
    const double t = static_cast<double>(k) / steps;
    unsigned i, j;
    double cell_cost = 0.0;
    if (grid.worldToMap(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), i, j))
    {
      const std::uint8_t c = grid.data[grid.index(i, j)];
      if (!model.traversable(c))
        return std::numeric_limits<double>::infinity();
      cell_cost = c == social_layer::costs::NO_INFORMATION ? 127.0 : static_cast<double>(c);
    }
    total += ds * (model.neutral_cost + model.cost_factor * cell_cost) / model.neutral_cost;
  }
  return total;
}

Path2 shortcutPath(const social_layer::core::GridView& grid, const PathCostModel& model, const Path2& path)
{
  if (path.size() < 3)
    return path;
  // Cost of the original path up to each vertex, measured the same way as a shortcut.
  std::vector<double> prefix(path.size(), 0.0);
  for (std::size_t k = 1; k < path.size(); ++k)
  {
    const double c = segmentCost(grid, model, path[k - 1], path[k]);
    // an edge the sampling finds blocked (the start cell may be inscribed) is kept as it is
    prefix[k] = prefix[k - 1] + (std::isfinite(c) ? c : std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y));
  }
  std::vector<std::size_t> anchors{ 0 };
  std::size_t a = 0;
  while (a + 1 < path.size())
  {
    std::size_t best = a + 1;
    for (std::size_t j = a + 2; j < path.size(); ++j)
    {
      const double c = segmentCost(grid, model, path[a], path[j]);
      if (!(c <= prefix[j] - prefix[a] + 1e-9))
        break;  // greedy: the first run that cannot be cut ends the segment
      best = j;
    }
    anchors.push_back(best);
    a = best;
  }
  Path2 out;
  out.push_back(path.front());
  for (std::size_t k = 1; k < anchors.size(); ++k)
  {
    const Point2& p = path[anchors[k - 1]];
    const Point2& q = path[anchors[k]];
    const double len = std::hypot(q.x - p.x, q.y - p.y);
    const int n = std::max(1, static_cast<int>(std::round(len / grid.resolution)));
    for (int s = 1; s <= n; ++s)
    {
      const double t = static_cast<double>(s) / n;
      out.push_back(Point2{ p.x + t * (q.x - p.x), p.y + t * (q.y - p.y) });
    }
  }
  return out;
}

}  // namespace core
}  // namespace dwa_social
