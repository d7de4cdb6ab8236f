// The layered costmap host (see layered_costmap.h).
#include "social_layer/core/layered_costmap.h"

#include <limits>

namespace social_layer
{
namespace core
{
LayeredCostmap::LayeredCostmap(bool rolling_window, bool track_unknown_space)
  : rolling_window_(rolling_window), track_unknown_space_(track_unknown_space)
{
  costmap_.setDefaultValue(track_unknown_space ? costs::NO_INFORMATION : costs::FREE_SPACE);
}

void LayeredCostmap::resizeMap(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y)
{
  costmap_.resize(size_x, size_y, resolution, origin_x, origin_y);
  for (auto& layer : layers_)
    layer->matchSize(costmap_);
}

void LayeredCostmap::addLayer(std::shared_ptr<Layer> layer)
{
  layer->matchSize(costmap_);
  layer->onFootprintChanged(footprint_);
  layers_.push_back(std::move(layer));
}

void LayeredCostmap::setFootprint(const Footprint& footprint)
{
  footprint_ = footprint;
  for (auto& layer : layers_)
    layer->onFootprintChanged(footprint_);
}

void LayeredCostmap::updateMap(double robot_x, double robot_y, double robot_yaw)
{
  if (rolling_window_)
  {
    const double new_ox = robot_x - costmap_.sizeMetersX() / 2.0;
    const double new_oy = robot_y - costmap_.sizeMetersY() / 2.0;
    costmap_.updateOrigin(new_ox, new_oy);
    for (auto& layer : layers_)
      layer->updateOrigin(costmap_.originX(), costmap_.originY());
  }

  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -std::numeric_limits<double>::infinity(), max_y = max_x;
  for (auto& layer : layers_)
  {
    if (!layer->enabled())
      continue;
    const double px = min_x, py = min_y, qx = max_x, qy = max_y;
    layer->updateBounds(robot_x, robot_y, robot_yaw, &min_x, &min_y, &max_x, &max_y);
    if (min_x > px || min_y > py || max_x < qx || max_y < qy)
    {
      // A layer may only grow the box; restore what the earlier layers asked for.
      ++bounds_violations_;
      min_x = std::min(min_x, px);
      min_y = std::min(min_y, py);
      max_x = std::max(max_x, qx);
      max_y = std::max(max_y, qy);
    }
  }

  if (full_repaint_)
  {
    min_x = min_y = -std::numeric_limits<double>::max();
    max_x = max_y = std::numeric_limits<double>::max();
    full_repaint_ = false;
  }
  Bounds box;
  box.min_x = min_x;
  box.min_y = min_y;
  box.max_x = max_x;
  box.max_y = max_y;
  last_window_ = costmap_.windowOf(box);
  if (last_window_.empty())
    return;
  costmap_.resetMap(last_window_.min_i, last_window_.min_j, last_window_.max_i, last_window_.max_j);
  for (auto& layer : layers_)
  {
    if (layer->enabled())
      layer->updateCosts(costmap_, last_window_.min_i, last_window_.min_j, last_window_.max_i, last_window_.max_j);
  }
}

void LayeredCostmap::reset()
{
  for (auto& layer : layers_)
    layer->reset();
  costmap_.resetMap();
  full_repaint_ = true;
}

bool LayeredCostmap::isCurrent() const
{
  return staleLayers().empty();
}

std::vector<std::string> LayeredCostmap::staleLayers() const
{
  std::vector<std::string> stale;
  for (const auto& layer : layers_)
    if (layer->enabled() && !layer->isCurrent())
      stale.push_back(layer->name());
  return stale;
}

}  // namespace core
}  // namespace social_layer
