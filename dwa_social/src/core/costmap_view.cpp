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

void CostmapView::setInflation(const InflationModel& inflation)
{
  if (inflation == inflation_)
    return;
  inflation_ = inflation;
  expected_resolution_ = 0.0;  // table rebuilt on the next update()
}

void CostmapView::rebuildOffsets(double resolution)
{
  offsets_.clear();
  spans_.clear();
  reach_ = 0;
  offsets_resolution_ = resolution;
  if (!have_footprint_)
  {
    round_ = true;  // no footprint: a point robot
    offsets_.push_back({ Offset{ 0, 0 } });
    spans_.push_back({ Span{ 0, 0, 1 } });
    return;
  }
  double rmax = 0.0;
  for (const auto& p : footprint_.polygon)
    rmax = std::max(rmax, std::hypot(p.x, p.y));
  // A round footprint (inscribed = circumscribed radius, to a quarter cell) needs no yaw bins.
  const bool round = footprint_.circumscribed_radius - footprint_.inscribed_radius < 0.25 * resolution;
  round_ = round;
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
    // cells are in row order, di increasing: group contiguous runs (the scan's inner loops vectorise)
    std::vector<Span> spans;
    for (const Offset& o : cells)
      if (!spans.empty() && spans.back().dj == o.dj && spans.back().di0 + spans.back().len == o.di)
        ++spans.back().len;
      else
        spans.push_back(Span{ o.dj, o.di, 1 });
    spans_.push_back(std::move(spans));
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
  rebuildSocialGrid();
}

void CostmapView::rebuildSocialGrid()
{
  const std::size_t n = static_cast<std::size_t>(grid_.size_x) * grid_.size_y;
  social_grid_.resize(n);
  if (!inflation_.valid() || !obstacle_distance_.hasSeeds())
  {
    for (std::size_t i = 0; i < n; ++i)
      social_grid_[i] = grid_.data[i] < costs::INSCRIBED_INFLATED_OBSTACLE ? grid_.data[i] : costs::FREE_SPACE;
    return;
  }
  const double res = grid_.resolution;
  if (expected_resolution_ != res)
  {
    // The inflation layer's kernel: cells up to ceil(inflation_radius / resolution) cell lengths away.
    const int cell_radius = static_cast<int>(std::ceil(inflation_.inflation_radius / res));
    const std::size_t max_key = static_cast<std::size_t>(cell_radius) * static_cast<std::size_t>(cell_radius);
    expected_.assign(max_key + 1, costs::FREE_SPACE);
    for (std::size_t key = 0; key <= max_key; ++key)
    {
      const double d = std::sqrt(static_cast<double>(key)) * res;
      if (key == 0)
        expected_[key] = costs::LETHAL_OBSTACLE;
      else if (d <= inflation_.inscribed_radius)
        expected_[key] = costs::INSCRIBED_INFLATED_OBSTACLE;
      else
        expected_[key] = static_cast<std::uint8_t>((costs::INSCRIBED_INFLATED_OBSTACLE - 1) *
                                                   std::exp(-inflation_.cost_scaling_factor * (d - inflation_.inscribed_radius)));
    }
    expected_resolution_ = res;
  }
  const unsigned sx = grid_.size_x, sy = grid_.size_y;
  const float inv_res2 = static_cast<float>(1.0 / (res * res));
  const float key_limit = static_cast<float>(expected_.size()) - 0.5f;
  for (unsigned j = 0; j < sy; ++j)
  {
    const std::size_t row = static_cast<std::size_t>(j) * sx;
    for (unsigned i = 0; i < sx; ++i)
    {
      const std::uint8_t c = grid_.data[row + i];
      if (c == costs::FREE_SPACE || c >= costs::INSCRIBED_INFLATED_OBSTACLE)
      {
        social_grid_[row + i] = costs::FREE_SPACE;
        continue;
      }
      // squared distance in cells (an integer for the exact transform), the inflation's cost there
      const float d = obstacle_distance_.at(i, j);
      const float key = d * d * inv_res2;
      const std::uint8_t e = key < key_limit ? expected_[static_cast<std::size_t>(key + 0.5f)] : costs::FREE_SPACE;
      // the inflation's value (to one unit of rounding) is a wall halo, anything else a social cost
      const bool halo = e != costs::FREE_SPACE && c + 1 >= e && c <= e + 1;
      social_grid_[row + i] = halo ? costs::FREE_SPACE : c;
    }
  }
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

// One pass over the cells under the footprint with its centre in cell (ci, cj): the highest cost
// (unknown left out), the highest of social_grid_, whether a lethal or an unknown cell (off the grid
// counts as unknown) is under it (in the interior only when `flags`; always near the border).
CostmapView::CellScan CostmapView::scanCells(int ci, int cj, std::size_t bin, bool flags) const
{
  const auto& cells = offsets_[bin];
  const int sx = static_cast<int>(grid_.size_x), sy = static_cast<int>(grid_.size_y);
  CellScan s;
  auto visit = [&s](std::uint8_t c, std::uint8_t soc) {
    const bool unknown = c == costs::NO_INFORMATION;
    s.unknown |= unknown;
    s.lethal |= c == costs::LETHAL_OBSTACLE;
    const std::uint8_t known = unknown ? costs::FREE_SPACE : c;
    s.max_cost = known > s.max_cost ? known : s.max_cost;
    s.social = soc > s.social ? soc : s.social;
  };
  if (ci >= reach_ && cj >= reach_ && ci + reach_ < sx && cj + reach_ < sy)
  {
    // Interior: branch-free loops over row runs. max over (v + 1) mod 256 ranks NO_INFORMATION (255 -> 0)
    // below every cost, so "highest known cost" needs no test; the lethal / unknown flags only matter for
    // a polygon (a round footprint's collision is its centre cell's).
    const std::ptrdiff_t base = static_cast<std::ptrdiff_t>(cj) * sx + ci;
    std::uint8_t shifted_max = 0, social = 0, lethal_any = 0, raw_max = 0;
    for (const Span& sp : spans_[bin])
    {
      const std::ptrdiff_t k = base + static_cast<std::ptrdiff_t>(sp.dj) * sx + sp.di0;
      const std::uint8_t* c = grid_.data + k;
      const std::uint8_t* soc = social_grid_.data() + k;
      for (int n = 0; n < sp.len; ++n)
      {
        const std::uint8_t shifted = static_cast<std::uint8_t>(c[n] + 1);
        shifted_max = shifted > shifted_max ? shifted : shifted_max;
        social = soc[n] > social ? soc[n] : social;
      }
      if (flags)
        for (int n = 0; n < sp.len; ++n)
        {
          lethal_any |= static_cast<std::uint8_t>(c[n] == costs::LETHAL_OBSTACLE);
          raw_max = c[n] > raw_max ? c[n] : raw_max;
        }
    }
    const std::uint8_t max_cost = shifted_max == 0 ? costs::FREE_SPACE : static_cast<std::uint8_t>(shifted_max - 1);
    const bool lethal = lethal_any != 0;
    const bool unknown = raw_max == costs::NO_INFORMATION;
    s.max_cost = max_cost;
    s.social = social;
    s.lethal = lethal;
    s.unknown = unknown;
    return s;
  }
  for (const Offset& o : cells)
  {
    const int i = ci + o.di, j = cj + o.dj;
    if (i < 0 || j < 0 || i >= sx || j >= sy)
    {
      visit(costs::NO_INFORMATION, costs::FREE_SPACE);
      continue;
    }
    const std::size_t k = static_cast<std::size_t>(j) * sx + i;
    visit(grid_.data[k], social_grid_[k]);
  }
  return s;
}

PoseCost CostmapView::cellPoseCost(int ci, int cj, std::size_t bin) const
{
  PoseCost pc;
  const int sx = static_cast<int>(grid_.size_x), sy = static_cast<int>(grid_.size_y);
  const std::uint8_t c = (ci < 0 || cj < 0 || ci >= sx || cj >= sy)
                             ? costs::NO_INFORMATION
                             : grid_.data[static_cast<std::size_t>(cj) * sx + ci];
  // Round: a point check of the centre (the inflation has grown every obstacle by the inscribed radius).
  if (round_ && (c == costs::NO_INFORMATION ? unknown_is_lethal_ : c >= costs::INSCRIBED_INFLATED_OBSTACLE))
  {
    pc.collision = c;
    return pc;
  }
  const CellScan s = scanCells(ci, cj, bin, !round_);
  if (!round_)
  {
    // Polygon: 254 anywhere under it, unknown per policy; 253 does not collide.
    if (s.lethal)
      pc.collision = costs::LETHAL_OBSTACLE;
    else if (s.unknown && unknown_is_lethal_)
      pc.collision = costs::NO_INFORMATION;
    if (pc.colliding())
      return pc;
  }
  pc.max_cost = s.max_cost;
  // The centre cell's cost is the pose's cost (inflation costs are meant to be read there); costs under
  // the rest of the footprint count when they are not the inflation's (social_grid_).
  std::uint8_t centre = c < costs::INSCRIBED_INFLATED_OBSTACLE ? c : costs::FREE_SPACE;
  if (!count_wall_halo_ && centre != costs::FREE_SPACE)  // (in the grid: off-grid cells are 255)
    centre = social_grid_[static_cast<std::size_t>(cj) * static_cast<std::size_t>(sx) + static_cast<std::size_t>(ci)];
  pc.social = std::max(centre, s.social);
  return pc;
}

std::uint8_t CostmapView::footprintCost(const Pose2& pose) const
{
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta) || offsets_.empty())
    return costs::NO_INFORMATION;
  int ci, cj;
  grid_.worldToMapNoBounds(pose.x, pose.y, ci, cj);
  const CellScan s = scanCells(ci, cj, yawBin(pose.theta), true);
  return s.unknown && unknown_is_lethal_ ? costs::NO_INFORMATION : s.max_cost;
}

PoseCost CostmapView::poseCost(const Pose2& pose) const
{
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta) || offsets_.empty())
  {
    PoseCost pc;
    pc.collision = costs::NO_INFORMATION;  // a pose that cannot be placed always collides
    return pc;
  }
  int ci, cj;
  grid_.worldToMapNoBounds(pose.x, pose.y, ci, cj);
  return cellPoseCost(ci, cj, yawBin(pose.theta));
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
  PoseCost last_cost;
  for (std::size_t k = 1; k < traj.poses.size(); ++k)
  {
    const Pose2& p = traj.poses[k];
    int ci, cj;
    grid_.worldToMapNoBounds(p.x, p.y, ci, cj);
    const std::size_t bin = yawBin(p.theta);
    // consecutive poses often share a cell (granularity below the resolution): reuse the cost
    if (ci != last_i || cj != last_j || bin != last_bin)
    {
      last_cost = cellPoseCost(ci, cj, bin);
      last_i = ci;
      last_j = cj;
      last_bin = bin;
    }
    if (last_cost.colliding())
    {
      stats.collision = true;
      stats.collision_index = k;
      stats.collision_distance = traj.arcLength(k);
      stats.collision_cost = last_cost.collision;
      return;
    }
    stats.max_cost = std::max(stats.max_cost, last_cost.max_cost);
    if (last_cost.social > social_floor_)
      stats.social_cost += static_cast<double>(last_cost.social - social_floor_) * traj.dt;
    stats.min_clearance = std::min(stats.min_clearance, clearance(p));
  }
}

}  // namespace core
}  // namespace dwa_social
