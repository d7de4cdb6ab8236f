// Static layer core (see static_layer.h).
#include "social_layer/core/static_layer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace social_layer
{
namespace core
{
void StaticLayerParams::validate() const
{
  if (lethal_cost_threshold < 0 || lethal_cost_threshold > 100)
    throw std::invalid_argument("lethal_cost_threshold must be in [0, 100], got " +
                                std::to_string(lethal_cost_threshold));
  if (unknown_cost_value < -1 || unknown_cost_value > 255)
    throw std::invalid_argument("unknown_cost_value must be in [-1, 255], got " + std::to_string(unknown_cost_value));
}

StaticLayer::StaticLayer(const StaticLayerParams& params) : params_(params)
{
  params_.validate();
  map_.setDefaultValue(costs::NO_INFORMATION);
}

std::uint8_t StaticLayer::interpretValue(std::int8_t raw) const
{
  // As costmap_2d: compare as unsigned char, so unknown_cost_value -1 matches 255 (-1 as int8).
  const unsigned char value = static_cast<unsigned char>(raw);
  const unsigned char unknown = static_cast<unsigned char>(params_.unknown_cost_value);
  if (value == unknown)
    return params_.track_unknown_space ? costs::NO_INFORMATION : costs::FREE_SPACE;
  if (value >= params_.lethal_cost_threshold)
    return costs::LETHAL_OBSTACLE;
  if (params_.trinary_costmap)
    return costs::FREE_SPACE;
  const double scale = static_cast<double>(value) / params_.lethal_cost_threshold;
  return static_cast<std::uint8_t>(scale * costs::LETHAL_OBSTACLE);
}

void StaticLayer::setMap(const OccupancyMap& map)
{
  if (map.data.size() != static_cast<std::size_t>(map.width) * map.height)
    throw std::invalid_argument("map data has " + std::to_string(map.data.size()) + " cells, expected width*height = " +
                                std::to_string(static_cast<std::size_t>(map.width) * map.height));
  Costmap costs_grid(map.width, map.height, map.resolution, map.origin_x, map.origin_y, costs::NO_INFORMATION);
  std::uint8_t* out = costs_grid.data();
  for (std::size_t k = 0; k < map.data.size(); ++k)
    out[k] = interpretValue(map.data[k]);
  std::lock_guard<std::mutex> lock(mutex_);
  map_ = std::move(costs_grid);
  has_map_ = true;
  has_updated_data_ = true;
}

bool StaticLayer::hasMap() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return has_map_;
}

Costmap StaticLayer::mapCosts() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return map_;
}

void StaticLayer::setCostmapToMapTransform(double x, double y, double yaw)
{
  std::lock_guard<std::mutex> lock(mutex_);
  tf_x_ = x;
  tf_y_ = y;
  tf_yaw_ = yaw;
}

void StaticLayer::reset()
{
  std::lock_guard<std::mutex> lock(mutex_);
  has_updated_data_ = has_map_;
}

void StaticLayer::matchSize(const Costmap& master)
{
  std::lock_guard<std::mutex> lock(mutex_);
  master_aligned_ = has_map_ && master.sizeX() == map_.sizeX() && master.sizeY() == map_.sizeY() &&
                    std::abs(master.resolution() - map_.resolution()) < 1e-9 &&
                    std::abs(master.originX() - map_.originX()) < 1e-6 &&
                    std::abs(master.originY() - map_.originY()) < 1e-6;
  has_updated_data_ = has_map_;
}

void StaticLayer::updateBounds(double, double, double, double* min_x, double* min_y, double* max_x, double* max_y)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!has_map_)
    return;
  // Static master: repaint only when a new map arrived. Rolling master: the window moves, repaint the
  // map's extent (clipped to the window by the host).
  if (!has_updated_data_ && master_aligned_)
    return;
  // The map's extent in the costmap frame (its corners moved by the inverse transform).
  Bounds b;
  const double c = std::cos(tf_yaw_), s = std::sin(tf_yaw_);
  for (double mx : { map_.originX(), map_.originX() + map_.sizeMetersX() })
    for (double my : { map_.originY(), map_.originY() + map_.sizeMetersY() })
    {
      const double dx = mx - tf_x_, dy = my - tf_y_;
      b.expand(c * dx + s * dy, -s * dx + c * dy);
    }
  b.growInto(min_x, min_y, max_x, max_y);
  has_updated_data_ = false;
}

void StaticLayer::updateCosts(Costmap& master, int min_i, int min_j, int max_i, int max_j)
{
  if (!enabled_)
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!has_map_)
    return;
  std::uint8_t* m = master.data();
  const unsigned sx = master.sizeX();
  const double c = std::cos(tf_yaw_), s = std::sin(tf_yaw_);
  for (int j = min_j; j < max_j; ++j)
  {
    for (int i = min_i; i < max_i; ++i)
    {
      std::uint8_t cost;
      if (master_aligned_)
      {
        cost = map_.getCost(i, j);
      }
      else
      {
        double wx, wy;
        unsigned mx, my;
        master.mapToWorld(i, j, wx, wy);
        if (!map_.worldToMap(tf_x_ + c * wx - s * wy, tf_y_ + s * wx + c * wy, mx, my))
          continue;
        cost = map_.getCost(mx, my);
      }
      std::uint8_t& old = m[static_cast<std::size_t>(j) * sx + i];
      if (!params_.use_maximum)
        old = cost;  // costmap_2d's updateWithTrueOverwrite
      else if (cost != costs::NO_INFORMATION && (old == costs::NO_INFORMATION || old < cost))
        old = cost;
    }
  }
}

}  // namespace core
}  // namespace social_layer
