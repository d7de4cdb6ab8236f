#include "dwa_social/critics/path_alignment.h"

#include <algorithm>
#include <cmath>

namespace dwa_social
{
namespace critics
{
void PathAlignmentCritic::prepare(const core::CriticContext& ctx)
{
  active_ = false;
  if (ctx.plan == nullptr || ctx.plan->size() < 1 || ctx.view == nullptr)
    return;
  grid_ = ctx.view->grid();
  const std::size_t n = static_cast<std::size_t>(grid_.size_x) * grid_.size_y;
  if (n == 0)
    return;
  seeds_.assign(n, 0);
  // Rasterise the plan from the robot's nearest vertex on (the part behind is not to be followed).
  const core::Path2& plan = *ctx.plan;
  const double step = 0.5 * grid_.resolution;
  bool any = false;
  auto mark = [&](double x, double y) {
    unsigned i, j;
    if (grid_.worldToMap(x, y, i, j))
    {
      seeds_[grid_.index(i, j)] = 1;
      any = true;
    }
  };
  const std::size_t from = std::min(ctx.plan_nearest, plan.size() - 1);
  mark(plan[from].x, plan[from].y);
  for (std::size_t k = from; k + 1 < plan.size(); ++k)
  {
    const double dx = plan[k + 1].x - plan[k].x, dy = plan[k + 1].y - plan[k].y;
    const int m = std::max(1, static_cast<int>(std::ceil(std::hypot(dx, dy) / step)));
    for (int s = 1; s <= m; ++s)
      mark(plan[k].x + dx * s / m, plan[k].y + dy * s / m);
  }
  if (!any)
    return;  // plan entirely off the local grid: every candidate would score alike
  distance_.compute(seeds_, grid_.size_x, grid_.size_y, grid_.resolution);
  off_grid_distance_ = std::hypot(grid_.size_x, grid_.size_y) * grid_.resolution;
  active_ = true;
}

core::CriticScore PathAlignmentCritic::score(const core::Trajectory& traj, const core::FootprintStats&) const
{
  if (!active_)
    return core::CriticScore::value(0.0);
  const core::Pose2& end = traj.poses.back();
  unsigned i, j;
  if (!grid_.worldToMap(end.x, end.y, i, j))
    return core::CriticScore::value(off_grid_distance_);
  return core::CriticScore::value(distance_.at(i, j));
}

}  // namespace critics
}  // namespace dwa_social
