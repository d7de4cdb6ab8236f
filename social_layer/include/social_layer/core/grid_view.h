// A non-owning view of a uint8 cost grid (row-major, i = column/x, j = row/y), with world<->map
// conversion. Rendering code (personal space, inflation) works on a GridView so that the project's own
// Costmap and costmap_2d::Costmap2D (in the adapter) share one implementation.
#pragma once

#include <cmath>
#include <cstdint>

namespace social_layer
{
namespace core
{
struct GridView
{
  std::uint8_t* data = nullptr;
  unsigned size_x = 0;  // cells
  unsigned size_y = 0;  // cells
  double resolution = 0.05;  // m/cell
  double origin_x = 0.0;  // m, world position of the lower-left corner of cell (0, 0)
  double origin_y = 0.0;  // m

  unsigned index(unsigned mx, unsigned my) const { return my * size_x + mx; }

  //! World coordinates of the centre of cell (mx, my).
  void mapToWorld(int mx, int my, double& wx, double& wy) const
  {
    wx = origin_x + (mx + 0.5) * resolution;
    wy = origin_y + (my + 0.5) * resolution;
  }

  //! Cell containing (wx, wy); false when outside the grid.
  bool worldToMap(double wx, double wy, unsigned& mx, unsigned& my) const
  {
    if (!(wx >= origin_x && wy >= origin_y))
      return false;
    const double fx = (wx - origin_x) / resolution;
    const double fy = (wy - origin_y) / resolution;
    if (!(fx < size_x && fy < size_y))
      return false;
    mx = static_cast<unsigned>(fx);
    my = static_cast<unsigned>(fy);
    return true;
  }

  //! Cell index of (wx, wy) without bounds checking (may be negative or beyond the size).
  void worldToMapNoBounds(double wx, double wy, int& mx, int& my) const
  {
    // Clamp before the cast: boxes may be "everything" (+-1e30) and NaN must not reach an int cast.
    const double limit = 1e9;
    const double fx = std::floor((wx - origin_x) / resolution);
    const double fy = std::floor((wy - origin_y) / resolution);
    mx = static_cast<int>(fx > limit ? limit : (fx < -limit ? -limit : (fx == fx ? fx : -limit)));
    my = static_cast<int>(fy > limit ? limit : (fy < -limit ? -limit : (fy == fy ? fy : -limit)));
  }

  //! Cell index of (wx, wy) clamped into the grid.
  void worldToMapEnforceBounds(double wx, double wy, int& mx, int& my) const
  {
    worldToMapNoBounds(wx, wy, mx, my);
    mx = mx < 0 ? 0 : (mx >= static_cast<int>(size_x) ? static_cast<int>(size_x) - 1 : mx);
    my = my < 0 ? 0 : (my >= static_cast<int>(size_y) ? static_cast<int>(size_y) - 1 : my);
  }
};

}  // namespace core
}  // namespace social_layer
