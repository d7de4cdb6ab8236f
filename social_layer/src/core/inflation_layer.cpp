// Inflation layer core (see inflation_layer.h).
#include "social_layer/core/inflation_layer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace social_layer
{
namespace core
{
void InflationLayerParams::validate() const
{
  if (!(inflation_radius > 0.0) || !std::isfinite(inflation_radius))
    throw std::invalid_argument("inflation_radius must be > 0 m, got " + std::to_string(inflation_radius));
  if (!(cost_scaling_factor >= 0.0) || !std::isfinite(cost_scaling_factor))
    throw std::invalid_argument("cost_scaling_factor must be >= 0 1/m, got " + std::to_string(cost_scaling_factor));
}

InflationLayer::InflationLayer(const InflationLayerParams& params) : params_(params)
{
  params_.validate();
  rebuildKernel();
}

void InflationLayer::setParams(const InflationLayerParams& params)
{
  params.validate();
  std::lock_guard<std::mutex> lock(mutex_);
  params_ = params;
  rebuildKernel();
}

InflationLayerParams InflationLayer::params() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return params_;
}

std::uint8_t InflationLayer::computeCost(double distance_cells) const
{
  if (distance_cells == 0.0)
    return costs::LETHAL_OBSTACLE;
  const double d = distance_cells * resolution_;
  if (d <= inscribed_radius_)
    return costs::INSCRIBED_INFLATED_OBSTACLE;
  const double factor = std::exp(-params_.cost_scaling_factor * (d - inscribed_radius_));
  return static_cast<std::uint8_t>((costs::INSCRIBED_INFLATED_OBSTACLE - 1) * factor);
}

void InflationLayer::rebuildKernel()
{
  cell_radius_ = static_cast<int>(std::max(0.0, std::ceil(params_.inflation_radius / resolution_)));
  const int n = 2 * cell_radius_ + 1;
  kernel_.assign(static_cast<std::size_t>(n) * n, 0);
  for (int dy = -cell_radius_; dy <= cell_radius_; ++dy)
    for (int dx = -cell_radius_; dx <= cell_radius_; ++dx)
    {
      const double d = std::hypot(dx, dy);
      if (d <= cell_radius_)
        kernel_[static_cast<std::size_t>(dy + cell_radius_) * n + (dx + cell_radius_)] = computeCost(d);
    }
  need_reinflation_ = true;
}

void InflationLayer::matchSize(const Costmap& master)
{
  std::lock_guard<std::mutex> lock(mutex_);
  resolution_ = master.resolution();
  rebuildKernel();
}

void InflationLayer::onFootprintChanged(const Footprint& footprint)
{
  std::lock_guard<std::mutex> lock(mutex_);
  inscribed_radius_ = footprint.inscribed_radius;
  rebuildKernel();
}

void InflationLayer::updateBounds(double, double, double, double* min_x, double* min_y, double* max_x, double* max_y)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (need_reinflation_)
  {
    // Kernel changed: repaint everything (costmap_2d does the same).
    *min_x = *min_y = -std::numeric_limits<double>::max();
    *max_x = *max_y = std::numeric_limits<double>::max();
    need_reinflation_ = false;
    return;
  }
  if (!(*min_x <= *max_x))
    return;  // nothing changed below this layer
  // Obstacles just outside the box inflate into it; obstacles removed inside it deflate cells around.
  *min_x -= params_.inflation_radius;
  *min_y -= params_.inflation_radius;
  *max_x += params_.inflation_radius;
  *max_y += params_.inflation_radius;
}

void InflationLayer::updateCosts(Costmap& master, int min_i, int min_j, int max_i, int max_j)
{
  if (!enabled_)
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  const int sx = static_cast<int>(master.sizeX()), sy = static_cast<int>(master.sizeY());
  if (sx == 0 || sy == 0 || min_i >= max_i || min_j >= max_j)
    return;
  const int R = cell_radius_;
  const int n = 2 * R + 1;
  // Obstacles up to R cells outside the window still inflate cells inside it.
  const int si0 = std::max(0, min_i - R), sj0 = std::max(0, min_j - R);
  const int si1 = std::min(sx, max_i + R), sj1 = std::min(sy, max_j + R);
  std::uint8_t* m = master.data();
  // Costs are computed into a scratch copy of the window so sources are not confused with results.
  const int ww = max_i - min_i;
  std::vector<std::uint8_t> inflated(static_cast<std::size_t>(ww) * (max_j - min_j), 0);
  auto lethal = [&](int i, int j) { return m[static_cast<std::size_t>(j) * sx + i] == costs::LETHAL_OBSTACLE; };
  for (int j = sj0; j < sj1; ++j)
    for (int i = si0; i < si1; ++i)
    {
      if (!lethal(i, j))
        continue;
      // Interior lethal cells are never the nearest obstacle of a non-lethal cell.
      if (i > 0 && j > 0 && i < sx - 1 && j < sy - 1 && lethal(i - 1, j) && lethal(i + 1, j) && lethal(i, j - 1) &&
          lethal(i, j + 1))
        continue;
      const int i0 = std::max(min_i, i - R), i1 = std::min(max_i, i + R + 1);
      const int j0 = std::max(min_j, j - R), j1 = std::min(max_j, j + R + 1);
      for (int y = j0; y < j1; ++y)
      {
        const std::uint8_t* krow = &kernel_[static_cast<std::size_t>(y - j + R) * n + (i0 - i + R)];
        std::uint8_t* out = &inflated[static_cast<std::size_t>(y - min_j) * ww + (i0 - min_i)];
        for (int x = i0; x < i1; ++x, ++krow, ++out)
          if (*krow > *out)
            *out = *krow;
      }
    }
  for (int j = min_j; j < max_j; ++j)
    for (int i = min_i; i < max_i; ++i)
    {
      const std::uint8_t cost = inflated[static_cast<std::size_t>(j - min_j) * ww + (i - min_i)];
      std::uint8_t& old = m[static_cast<std::size_t>(j) * sx + i];
      if (old == costs::NO_INFORMATION)
      {
        if (params_.inflate_unknown ? cost > costs::FREE_SPACE : cost >= costs::INSCRIBED_INFLATED_OBSTACLE)
          old = cost;
      }
      else if (cost > old)
      {
        old = cost;
      }
    }
}

}  // namespace core
}  // namespace social_layer
