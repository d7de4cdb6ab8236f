// The costmap grid (see costmap.h).
#include "social_layer/core/costmap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace social_layer
{
namespace core
{
Costmap::Costmap(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y,
                 std::uint8_t default_value)
  : default_value_(default_value)
{
  resize(size_x, size_y, resolution, origin_x, origin_y);
}

void Costmap::resize(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y)
{
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::invalid_argument("resolution must be a positive number of metres per cell, got " +
                                std::to_string(resolution));
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y))
    throw std::invalid_argument("origin_x/origin_y must be finite");
  size_x_ = size_x;
  size_y_ = size_y;
  resolution_ = resolution;
  origin_x_ = origin_x;
  origin_y_ = origin_y;
  data_.assign(static_cast<std::size_t>(size_x) * size_y, default_value_);
}

GridView Costmap::view()
{
  return GridView{ data_.data(), size_x_, size_y_, resolution_, origin_x_, origin_y_ };
}

GridView Costmap::view() const
{
  return GridView{ const_cast<std::uint8_t*>(data_.data()), size_x_, size_y_, resolution_, origin_x_, origin_y_ };
}

unsigned Costmap::cellDistance(double meters) const
{
  return static_cast<unsigned>(std::max(0.0, std::ceil(meters / resolution_)));
}

void Costmap::resetMap(int x0, int y0, int xn, int yn)
{
  x0 = std::max(0, x0);
  y0 = std::max(0, y0);
  xn = std::min(static_cast<int>(size_x_), xn);
  yn = std::min(static_cast<int>(size_y_), yn);
  if (xn <= x0)
    return;
  for (int y = y0; y < yn; ++y)
  {
    auto row = data_.begin() + static_cast<std::ptrdiff_t>(y) * size_x_;
    std::fill(row + x0, row + xn, default_value_);
  }
}

void Costmap::updateOrigin(double new_origin_x, double new_origin_y)
{
  // Shift by whole cells so the grid stays aligned with the world. The small tolerance makes an origin
  // that is already cell-aligned (e.g. the master's, passed on to a layer) map to the same shift
  // despite floating-point error.
  const int cell_ox = static_cast<int>(std::floor((new_origin_x - origin_x_) / resolution_ + 1e-6));
  const int cell_oy = static_cast<int>(std::floor((new_origin_y - origin_y_) / resolution_ + 1e-6));
  if (cell_ox == 0 && cell_oy == 0)
    return;
  const double snapped_x = origin_x_ + cell_ox * resolution_;
  const double snapped_y = origin_y_ + cell_oy * resolution_;

  // Overlap of the old grid in old-cell coordinates.
  const int sx = static_cast<int>(size_x_), sy = static_cast<int>(size_y_);
  const int lower_x = std::min(std::max(cell_ox, 0), sx);
  const int lower_y = std::min(std::max(cell_oy, 0), sy);
  const int upper_x = std::min(std::max(cell_ox + sx, 0), sx);
  const int upper_y = std::min(std::max(cell_oy + sy, 0), sy);

  std::vector<std::uint8_t> shifted(data_.size(), default_value_);
  for (int y = lower_y; y < upper_y; ++y)
  {
    const auto src = data_.begin() + static_cast<std::ptrdiff_t>(y) * sx + lower_x;
    const auto dst = shifted.begin() + static_cast<std::ptrdiff_t>(y - cell_oy) * sx + (lower_x - cell_ox);
    std::copy(src, src + (upper_x - lower_x), dst);
  }
  data_.swap(shifted);
  origin_x_ = snapped_x;
  origin_y_ = snapped_y;
}

CellWindow Costmap::windowOf(const Bounds& b) const
{
  CellWindow w;
  if (b.empty() || size_x_ == 0 || size_y_ == 0)
    return w;
  int x0, y0, xn, yn;
  view().worldToMapNoBounds(b.min_x, b.min_y, x0, y0);
  view().worldToMapNoBounds(b.max_x, b.max_y, xn, yn);
  w.min_i = std::max(0, x0);
  w.min_j = std::max(0, y0);
  w.max_i = std::min(static_cast<int>(size_x_), xn + 1);
  w.max_j = std::min(static_cast<int>(size_y_), yn + 1);
  return w;
}

}  // namespace core
}  // namespace social_layer
