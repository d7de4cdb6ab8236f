// The layer contract of a layered costmap (Lu et al. 2014), exactly costmap_2d's two passes:
//  1. updateBounds: each layer grows the box (world, metres) it needs to repaint; never shrinks it.
//  2. updateCosts: each layer writes its costs into the master grid inside the cell window.
// ROS-free: layers that need ROS inputs get them pushed in by their plugin glue (social_layer/ros/).
#pragma once

#include <string>

#include "social_layer/core/costmap.h"
#include "social_layer/core/footprint.h"

namespace social_layer
{
namespace core
{
class Layer
{
public:
  virtual ~Layer() = default;

  virtual void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                            double* max_x, double* max_y) = 0;
  virtual void updateCosts(Costmap& master, int min_i, int min_j, int max_i, int max_j) = 0;

  //! Forget everything observed (costmap_2d's reset).
  virtual void reset() {}
  //! The master grid changed geometry (resize); layers with their own grid follow it.
  virtual void matchSize(const Costmap& /*master*/) {}
  //! Rolling window: the master's origin moved to (origin_x, origin_y); grids follow, keeping overlap.
  virtual void updateOrigin(double /*origin_x*/, double /*origin_y*/) {}
  //! The robot footprint changed (inscribed/circumscribed radius).
  virtual void onFootprintChanged(const Footprint& /*footprint*/) {}

  //! False when the layer's inputs are stale (e.g. no scan within the expected period).
  virtual bool isCurrent() const { return current_; }

  const std::string& name() const { return name_; }
  void setName(const std::string& name) { name_ = name; }
  bool enabled() const { return enabled_; }
  void setEnabled(bool enabled) { enabled_ = enabled; }

protected:
  bool current_ = true;
  bool enabled_ = true;
  std::string name_;
};

}  // namespace core
}  // namespace social_layer
