#include "dwa_social/core/costmap_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "social_layer/core/cost_values.h"

namespace dwa_social
{
namespace core
{
namespace costs = social_layer::costs;

namespace
{
constexpr std::size_t kPolygonYawBins = 64;
constexpr double kTwoPi = 2.0 * M_PI;
}  // namespace

CostmapView::CostmapView(bool unknown_is_lethal, double clearance_max)
  : unknown_is_lethal_(unknown_is_lethal), clearance_max_(clearance_max)
{
}

void CostmapView::setOptions(bool unknown_is_lethal, double clearance_max)
{
  unknown_is_lethal_ = unknown_is_lethal;
  clearance_max_ = clearance_max;
}

void CostmapView::setFootprint(const sl::Footprint& footprint)
{
  footprint_ = footprint;
  have_footprint_ = !footprint.polygon.empty();
  offsets_resolution_ = 0.0;  // rebuilt on the next update()
}

void CostmapView::rebuildOffsets(double resolution)
{
  offsets_.clear();
  reach_ = 0;
  offsets_resolution_ = resolution;
  if (!have_footprint_)
  {
    offsets_.push_back({ Offset{ 0, 0 } });
    return;
  }
  double rmax = 0.0;
  for (const auto& p : footprint_.polygon)
    rmax = std::max(rmax, std::hypot(p.x, p.y));
  // A round footprint (inscribed = circumscribed radius, to a quarter cell) needs no yaw bins.
  const bool round = footprint_.circumscribed_radius - footprint_.inscribed_radius < 0.25 * resolution;
  const std::size_t bins = round ? 1 : kPolygonYawBins;
  const int r_cells = static_cast<int>(std::ceil(rmax / resolution)) + 1;
  for (std::size_t b = 0; b < bins; ++b)
  {
    const double yaw = kTwoPi * static_cast<double>(b) / static_cast<double>(bins);
    const auto poly = sl::transformFootprint(0.0, 0.0, yaw, footprint_.polygon);
    std::vector<char> mark(static_cast<std::size_t>((2 * r_cells + 1) * (2 * r_cells + 1)), 0);
    auto set = [&](int di, int dj) {
      if (std::abs(di) <= r_cells && std::abs(dj) <= r_cells)
        mark[static_cast<std::size_t>((dj + r_cells) * (2 * r_cells + 1) + (di + r_cells))] = 1;
    };
    set(0, 0);
    // cells whose centre is inside the polygon
    for (int dj = -r_cells; dj <= r_cells; ++dj)
      for (int di = -r_cells; di <= r_cells; ++di)
        if (sl::pointInPolygon(poly, di * resolution, dj * resolution))
          set(di, dj);
    // cells the outline passes through (thin footprints and edges between cell centres)
    for (std::size_t e = 0; e < poly.size(); ++e)
    {
      const auto& a = poly[e];
      const auto& c = poly[(e + 1) % poly.size()];
      const double len = std::hypot(c.x - a.x, c.y - a.y);
      const int n = std::max(1, static_cast<int>(std::ceil(len / (0.25 * resolution))));
      for (int s = 0; s <= n; ++s)
      {
        const double t = static_cast<double>(s) / n;
        const double x = a.x + t * (c.x - a.x), y = a.y + t * (c.y - a.y);
        set(static_cast<int>(std::floor(x / resolution + 0.5)), static_cast<int>(std::floor(y / resolution + 0.5)));
      }
    }
    std::vector<Offset> cells;
    for (int dj = -r_cells; dj <= r_cells; ++dj)
      for (int di = -r_cells; di <= r_cells; ++di)
        if (mark[static_cast<std::size_t>((dj + r_cells) * (2 * r_cells + 1) + (di + r_cells))])
        {
          cells.push_back(Offset{ di, dj });
          reach_ = std::max({ reach_, std::abs(di), std::abs(dj) });
        }
    offsets_.push_back(std::move(cells));
  }
}

void CostmapView::update(const sl::GridView& grid)
{
  grid_ = grid;
  if (offsets_.empty() || offsets_resolution_ != grid.resolution)
    rebuildOffsets(grid.resolution);
  const std::size_t n = static_cast<std::size_t>(grid.size_x) * grid.size_y;
  seeds_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    seeds_[i] = grid.data[i] == costs::LETHAL_OBSTACLE;
  obstacle_distance_.compute(seeds_, grid.size_x, grid.size_y, grid.resolution);
}

bool CostmapView::isColliding(std::uint8_t cost) const
{
  if (cost == costs::NO_INFORMATION)
    return unknown_is_lethal_;
  return cost >= costs::INSCRIBED_INFLATED_OBSTACLE;
}

std::size_t CostmapView::yawBin(double theta) const
{
  const std::size_t bins = offsets_.size();
  if (bins <= 1)
    return 0;
  double t = std::fmod(theta, kTwoPi);
  if (t < 0.0)
    t += kTwoPi;
  const auto b = static_cast<std::size_t>(std::lround(t / kTwoPi * static_cast<double>(bins)));
  return b % bins;
}

// Highest cost under the footprint with its centre in cell (ci, cj). Unknown cells count as 255 when
// they are lethal, else as free; off-grid cells are unknown.
std::uint8_t CostmapView::cellFootprintCost(int ci, int cj, std::size_t bin) const
{
  const auto& cells = offsets_[bin];
  const int sx = static_cast<int>(grid_.size_x), sy = static_cast<int>(grid_.size_y);
  const std::uint8_t unknown = unknown_is_lethal_ ? costs::NO_INFORMATION : costs::FREE_SPACE;
  std::uint8_t best = 0;
  if (ci >= reach_ && cj >= reach_ && ci + reach_ < sx && cj + reach_ < sy)
  {
    const std::uint8_t* centre = grid_.data + static_cast<std::ptrdiff_t>(cj) * sx + ci;
    for (const Offset& o : cells)
    {
      std::uint8_t c = centre[o.dj * sx + o.di];
      c = c == costs::NO_INFORMATION ? unknown : c;
      best = c > best ? c : best;
    }
    return best;
  }
  for (const Offset& o : cells)
  {
    const int i = ci + o.di, j = cj + o.dj;
    std::uint8_t c = (i < 0 || j < 0 || i >= sx || j >= sy) ? costs::NO_INFORMATION
                                                              : grid_.data[static_cast<std::size_t>(j) * sx + i];
    c = c == costs::NO_INFORMATION ? unknown : c;
    best = c > best ? c : best;
  }
  return best;
}

std::uint8_t CostmapView::footprintCost(const Pose2& pose) const
{
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta) || offsets_.empty())
    return costs::NO_INFORMATION;
  int ci, cj;
  grid_.worldToMapNoBounds(pose.x, pose.y, ci, cj);
  return cellFootprintCost(ci, cj, yawBin(pose.theta));
}

double CostmapView::clearance(const Pose2& pose) const
{
  int ci, cj;
  grid_.worldToMapNoBounds(pose.x, pose.y, ci, cj);
  if (ci < 0 || cj < 0 || ci >= static_cast<int>(grid_.size_x) || cj >= static_cast<int>(grid_.size_y))
    return clearance_max_;  // nothing known there; off-grid poses are handled by the collision check
  const double d = obstacle_distance_.at(static_cast<unsigned>(ci), static_cast<unsigned>(cj)) -
                   footprint_.circumscribed_radius;
  return std::min(clearance_max_, std::max(0.0, d));
}

void CostmapView::evaluate(const Trajectory& traj, FootprintStats& stats) const
{
  stats = FootprintStats();
  stats.collision_distance = std::numeric_limits<double>::infinity();
  stats.min_clearance = clearance_max_;
  int last_i = std::numeric_limits<int>::min(), last_j = 0;
  std::size_t last_bin = 0;
  std::uint8_t last_cost = 0;
  for (std::size_t k = 1; k < traj.poses.size(); ++k)
  {
    const Pose2& p = traj.poses[k];
    int ci, cj;
    grid_.worldToMapNoBounds(p.x, p.y, ci, cj);
    const std::size_t bin = yawBin(p.theta);
    // consecutive poses often share a cell (granularity below the resolution): reuse the cost
    if (ci != last_i || cj != last_j || bin != last_bin)
    {
      last_cost = cellFootprintCost(ci, cj, bin);
      last_i = ci;
      last_j = cj;
      last_bin = bin;
    }
    if (isColliding(last_cost))
    {
      stats.collision = true;
      stats.collision_index = k;
      stats.collision_distance = traj.arcLength(k);
      stats.collision_cost = last_cost;
      return;
    }
    stats.max_cost = std::max(stats.max_cost, last_cost);
    stats.social_cost += static_cast<double>(last_cost == costs::NO_INFORMATION ? 0 : last_cost) * traj.dt;
    stats.min_clearance = std::min(stats.min_clearance, clearance(p));
  }
}

}  // namespace core
}  // namespace dwa_social
