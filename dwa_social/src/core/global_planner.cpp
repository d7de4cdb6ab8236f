#include "dwa_social/core/global_planner.h"

#include <cmath>
#include <limits>
#include <queue>
#include <sstream>
#include <utility>

#include "dwa_social/core/path_shortcut.h"
#include "dwa_social/core/validation.h"
#include "social_layer/core/cost_values.h"

namespace dwa_social
{
namespace core
{
namespace costs = social_layer::costs;

void GlobalPlannerParams::validate() const
{
  requireParam(neutral_cost > 0.0, "neutral_cost", neutral_cost, "> 0");
  requireParam(cost_factor >= 0.0, "cost_factor", cost_factor, ">= 0");
}

GlobalPlanner::GlobalPlanner(const GlobalPlannerParams& params) : params_(params)
{
  params_.validate();
}

void GlobalPlanner::setParams(const GlobalPlannerParams& params)
{
  params.validate();
  params_ = params;
}

bool GlobalPlanner::traversable(std::uint8_t cost) const
{
  if (cost == costs::NO_INFORMATION)
    return params_.allow_unknown;
  return cost < costs::INSCRIBED_INFLATED_OBSTACLE;
}

GlobalPlan GlobalPlanner::makePlan(const social_layer::core::GridView& grid, double sx, double sy, double gx,
                                   double gy)
{
  GlobalPlan plan;
  unsigned si, sj, gi, gj;
  if (!grid.worldToMap(sx, sy, si, sj))
  {
    plan.reason = "start is off the global costmap";
    return plan;
  }
  if (!grid.worldToMap(gx, gy, gi, gj))
  {
    plan.reason = "goal is off the global costmap";
    return plan;
  }
  const std::uint8_t goal_cost = grid.data[grid.index(gi, gj)];
  if (!traversable(goal_cost))
  {
    std::ostringstream s;
    s << "goal cell has cost " << static_cast<int>(goal_cost) << " (obstacle, inscribed or unknown)";
    plan.reason = s.str();
    return plan;
  }
  const int nx = static_cast<int>(grid.size_x), ny = static_cast<int>(grid.size_y);
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  if (g_.size() != n)
  {
    g_.assign(n, 0.0f);
    parent_.assign(n, -1);
    closed_stamp_.assign(n, 0);
    stamp_ = 0;
  }
  // Stamps mark cells touched in this search (2*stamp: opened, 2*stamp+1: closed), no clearing pass.
  ++stamp_;
  const unsigned opened = 2 * stamp_, closed = 2 * stamp_ + 1;
  const int start = static_cast<int>(sj) * nx + static_cast<int>(si);
  const int goal = static_cast<int>(gj) * nx + static_cast<int>(gi);
  auto h = [&](int idx) {
    const double dx = idx % nx - static_cast<int>(gi), dy = idx / nx - static_cast<int>(gj);
    return std::sqrt(dx * dx + dy * dy);
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  g_[start] = 0.0f;
  parent_[start] = -1;
  closed_stamp_[start] = opened;
  open.push({ h(start), start });
  static const int dx8[8] = { 1, -1, 0, 0, 1, 1, -1, -1 };
  static const int dy8[8] = { 0, 0, 1, -1, 1, -1, 1, -1 };
  const double inv_neutral = 1.0 / params_.neutral_cost;
  bool found = false;
  while (!open.empty())
  {
    const int cur = open.top().second;
    open.pop();
    if (closed_stamp_[cur] == closed)
      continue;
    closed_stamp_[cur] = closed;
    ++plan.expanded;
    if (cur == goal)
    {
      found = true;
      break;
    }
    const int ci = cur % nx, cj = cur / nx;
    for (int k = 0; k < 8; ++k)
    {
      const int ni = ci + dx8[k], nj = cj + dy8[k];
      if (ni < 0 || nj < 0 || ni >= nx || nj >= ny)
        continue;
      const int nb = nj * nx + ni;
      if (closed_stamp_[nb] == closed)
        continue;
      const std::uint8_t c = grid.data[nb];
      if (!traversable(c))
        continue;
      // no corner cutting between two blocked orthogonal neighbours
      if (k >= 4 && (!traversable(grid.data[cj * nx + ni]) || !traversable(grid.data[nj * nx + ci])))
        continue;
      const double cell_cost = c == costs::NO_INFORMATION ? 127.0 : static_cast<double>(c);
      const double len = k >= 4 ? M_SQRT2 : 1.0;
      const double step = len * (params_.neutral_cost + params_.cost_factor * cell_cost) * inv_neutral;
      const double g = g_[cur] + step;
      if (closed_stamp_[nb] != opened || g < g_[nb])
      {
        g_[nb] = static_cast<float>(g);
        parent_[nb] = cur;
        closed_stamp_[nb] = opened;
        open.push({ g + h(nb), nb });
      }
    }
  }
  if (!found)
  {
    plan.reason = "no path: the goal is not reachable through free or non-lethal cells";
    return plan;
  }
  std::vector<int> cells;
  for (int c = goal; c != -1; c = parent_[c])
    cells.push_back(c);
  plan.path.reserve(cells.size());
  for (auto it = cells.rbegin(); it != cells.rend(); ++it)
  {
    double wx, wy;
    grid.mapToWorld(*it % nx, *it / nx, wx, wy);
    plan.path.push_back(social_layer::core::Point2{ wx, wy });
  }
  plan.path.front() = social_layer::core::Point2{ sx, sy };
  if (plan.path.size() == 1)
    plan.path.push_back(social_layer::core::Point2{ gx, gy });
  else
    plan.path.back() = social_layer::core::Point2{ gx, gy };
  plan.cost = g_[goal] * grid.resolution;
  if (params_.shortcut_path && plan.path.size() > 2)
  {
    PathCostModel model;
    model.neutral_cost = params_.neutral_cost;
    model.cost_factor = params_.cost_factor;
    model.traversable = [this](std::uint8_t c) { return traversable(c); };
    plan.path = shortcutPath(grid, model, plan.path);
    plan.cost = pathCost(grid, plan.path);
  }
  plan.ok = true;
  return plan;
}

bool GlobalPlanner::isBlocked(const social_layer::core::GridView& grid, const Path2& path, std::size_t from) const
{
  for (std::size_t k = from; k < path.size(); ++k)
  {
    unsigned i, j;
    if (!grid.worldToMap(path[k].x, path[k].y, i, j))
      continue;
    if (k == from)
      continue;  // the robot's own cell may be inscribed; that is not a blocked route
    if (!traversable(grid.data[grid.index(i, j)]))
      return true;
  }
  return false;
}

double GlobalPlanner::pathCost(const social_layer::core::GridView& grid, const Path2& path, std::size_t from) const
{
  double total = 0.0;
  for (std::size_t k = from + 1; k < path.size(); ++k)
  {
    const double len = std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
    double cell_cost = 0.0;
    unsigned i, j;
    if (grid.worldToMap(path[k].x, path[k].y, i, j))
    {
      const std::uint8_t c = grid.data[grid.index(i, j)];
      if (!traversable(c))
        return std::numeric_limits<double>::infinity();
      cell_cost = c == costs::NO_INFORMATION ? 127.0 : static_cast<double>(c);
    }
    total += len * (params_.neutral_cost + params_.cost_factor * cell_cost) / params_.neutral_cost;
  }
  return total;
}

}  // namespace core
}  // namespace dwa_social
