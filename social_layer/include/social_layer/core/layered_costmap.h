// The layered costmap host (Lu et al. 2014; costmap_2d's LayeredCostmap contract): layers grow one
// update box (updateBounds), the master grid is reset to its default only inside that box, then every
// enabled layer writes its costs there in order (updateCosts). A rolling window keeps the robot
// centred and shifts every layer's grid with the master.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "social_layer/core/bounds.h"
#include "social_layer/core/costmap.h"
#include "social_layer/core/footprint.h"
#include "social_layer/core/layer.h"

namespace social_layer
{
namespace core
{
class LayeredCostmap
{
public:
  //! @param rolling_window keep the robot in the centre of the map
  //! @param track_unknown_space master default is NO_INFORMATION (else FREE_SPACE)
  LayeredCostmap(bool rolling_window, bool track_unknown_space);

  //! Geometry of the master grid (cells, m/cell, m); every layer is told through matchSize.
  void resizeMap(unsigned size_x, unsigned size_y, double resolution, double origin_x, double origin_y);
  void addLayer(std::shared_ptr<Layer> layer);
  const std::vector<std::shared_ptr<Layer>>& layers() const { return layers_; }

  void setFootprint(const Footprint& footprint);
  const Footprint& footprint() const { return footprint_; }

  //! One update cycle at the robot pose (costmap frame, m, rad).
  void updateMap(double robot_x, double robot_y, double robot_yaw);
  //! Reset every layer and the master; the next updateMap repaints the whole grid.
  void reset();

  Costmap& costmap() { return costmap_; }
  const Costmap& costmap() const { return costmap_; }
  bool isRolling() const { return rolling_window_; }
  bool isTrackingUnknown() const { return track_unknown_space_; }
  //! All enabled layers current (fresh inputs)?
  bool isCurrent() const;
  //! Names of enabled layers that are not current.
  std::vector<std::string> staleLayers() const;
  //! Cell window repainted by the last updateMap (for incremental publishing).
  const CellWindow& lastUpdatedWindow() const { return last_window_; }
  //! Number of updateMap calls that found a layer shrinking the box (a contract violation).
  unsigned boundsViolations() const { return bounds_violations_; }

private:
  Costmap costmap_;
  bool rolling_window_;
  bool track_unknown_space_;
  std::vector<std::shared_ptr<Layer>> layers_;
  Footprint footprint_;
  CellWindow last_window_;
  unsigned bounds_violations_ = 0;
  bool full_repaint_ = false;
};

}  // namespace core
}  // namespace social_layer
