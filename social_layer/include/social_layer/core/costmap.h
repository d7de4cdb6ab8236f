// The costmap grid: uint8 cells of costmap_2d's values, a size in cells, a resolution, an origin,
// world<->map conversion and rolling-window origin shifts that keep the overlapping cells.
#pragma once

#include <cstdint>
#include <vector>

#include "social_layer/core/bounds.h"
#include "social_layer/core/cost_values.h"
#include "social_layer/core/grid_view.h"

namespace social_layer
{
namespace core
{
class Costmap
{
public:
  Costmap() = default;
  //! @throws std::invalid_argument for a non-positive or non-finite resolution.
  Costmap(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y,
          std::uint8_t default_value = costs::FREE_SPACE);

  //! Re-allocate to a new geometry; every cell takes the default value.
  void resize(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y);

  unsigned sizeX() const { return size_x_; }
  unsigned sizeY() const { return size_y_; }
  double resolution() const { return resolution_; }
  double originX() const { return origin_x_; }
  double originY() const { return origin_y_; }
  double sizeMetersX() const { return size_x_ * resolution_; }
  double sizeMetersY() const { return size_y_ * resolution_; }
  std::uint8_t defaultValue() const { return default_value_; }
  void setDefaultValue(std::uint8_t v) { default_value_ = v; }

  std::uint8_t getCost(unsigned mx, unsigned my) const { return data_[my * size_x_ + mx]; }
  void setCost(unsigned mx, unsigned my, std::uint8_t cost) { data_[my * size_x_ + mx] = cost; }
  std::uint8_t* data() { return data_.data(); }
  const std::uint8_t* data() const { return data_.data(); }

  GridView view();
  //! Read-only view (the data pointer must not be written through).
  GridView view() const;

  bool worldToMap(double wx, double wy, unsigned& mx, unsigned& my) const
  {
    mx = my = 0;
    return view().worldToMap(wx, wy, mx, my);
  }
  void mapToWorld(int mx, int my, double& wx, double& wy) const { view().mapToWorld(mx, my, wx, wy); }
  void worldToMapEnforceBounds(double wx, double wy, int& mx, int& my) const
  {
    view().worldToMapEnforceBounds(wx, wy, mx, my);
  }
  //! Number of cells covering a distance (ceil), as costmap_2d's cellDistance.
  unsigned cellDistance(double meters) const;

  //! Set every cell in the window [x0, xn) x [y0, yn) (clamped) to the default value.
  void resetMap(int x0, int y0, int xn, int yn);
  void resetMap() { resetMap(0, 0, size_x_, size_y_); }

  //! Move the origin to (new_origin_x, new_origin_y) snapped to whole cells; cells that stay inside
  //! keep their value, newly exposed cells take the default value (costmap_2d's updateOrigin).
  void updateOrigin(double new_origin_x, double new_origin_y);

  //! The window of cells touched by a world box, clamped into the grid (half-open).
  CellWindow windowOf(const Bounds& b) const;

private:
  unsigned size_x_ = 0;
  unsigned size_y_ = 0;
  double resolution_ = 0.05;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  std::uint8_t default_value_ = costs::FREE_SPACE;
  std::vector<std::uint8_t> data_;
};

}  // namespace core
}  // namespace social_layer
