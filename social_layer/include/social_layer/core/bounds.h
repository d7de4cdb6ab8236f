// Axis-aligned update box in world coordinates (metres) for the two-pass layer contract.
#pragma once

#include <algorithm>
#include <limits>

namespace social_layer
{
namespace core
{
struct Bounds
{
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();

  bool empty() const { return !(min_x <= max_x && min_y <= max_y); }

  void expand(double x, double y)
  {
    min_x = std::min(min_x, x);
    min_y = std::min(min_y, y);
    max_x = std::max(max_x, x);
    max_y = std::max(max_y, y);
  }

  void expand(const Bounds& other)
  {
    if (other.empty())
      return;
    expand(other.min_x, other.min_y);
    expand(other.max_x, other.max_y);
  }

  //! Grow the caller's box (costmap_2d's updateBounds out-parameters) to contain this one.
  void growInto(double* bmin_x, double* bmin_y, double* bmax_x, double* bmax_y) const
  {
    if (empty())
      return;
    *bmin_x = std::min(*bmin_x, min_x);
    *bmin_y = std::min(*bmin_y, min_y);
    *bmax_x = std::max(*bmax_x, max_x);
    *bmax_y = std::max(*bmax_y, max_y);
  }
};

//! A half-open window of cells [min_i, max_i) x [min_j, max_j).
struct CellWindow
{
  int min_i = 0;
  int min_j = 0;
  int max_i = 0;
  int max_j = 0;
  bool empty() const { return max_i <= min_i || max_j <= min_j; }
};

}  // namespace core
}  // namespace social_layer
