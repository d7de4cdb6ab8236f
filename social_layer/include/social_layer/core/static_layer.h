// Static layer (ROS-free): an occupancy map (values -1/0..100 as nav_msgs/OccupancyGrid) turned into
// costs with costmap_2d's rules (lethal_cost_threshold, unknown_cost_value, track_unknown_space,
// trinary_costmap). A non-rolling master takes the map's geometry (the glue resizes the layered
// costmap); a rolling master copies the map cells under its window by world position.
#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

#include "social_layer/core/layer.h"

namespace social_layer
{
namespace core
{
struct StaticLayerParams
{
  int lethal_cost_threshold = 100;  // occupancy (0..100) at or above which a cell is lethal
  int unknown_cost_value = -1;  // occupancy value meaning "unknown"
  bool track_unknown_space = true;  // unknown -> NO_INFORMATION (else FREE_SPACE)
  bool trinary_costmap = true;  // only free / lethal / unknown (else scale occupancy to 0..254)
  bool use_maximum = false;  // combine with max instead of overwriting
  //! @throws std::invalid_argument naming the parameter.
  void validate() const;
};

//! An occupancy grid as received (row-major, int8 -1..100).
struct OccupancyMap
{
  unsigned width = 0;  // cells
  unsigned height = 0;  // cells
  double resolution = 0.05;  // m/cell
  double origin_x = 0.0;  // m (origin yaw must be 0)
  double origin_y = 0.0;  // m
  std::vector<std::int8_t> data;
};

class StaticLayer : public Layer
{
public:
  explicit StaticLayer(const StaticLayerParams& params);

  //! Cost of one occupancy value (costmap_2d's StaticLayer::interpretValue).
  std::uint8_t interpretValue(std::int8_t value) const;
  //! Replace the map. @throws std::invalid_argument when data size != width * height.
  void setMap(const OccupancyMap& map);
  bool hasMap() const;
  //! The map as costs in its own geometry.
  Costmap mapCosts() const;
  //! Pose of the costmap frame in the map frame (m, rad), for a rolling costmap in another frame
  //! (e.g. costmap in odom, map in map). Identity by default.
  void setCostmapToMapTransform(double x, double y, double yaw);

  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                    double* max_x, double* max_y) override;
  void updateCosts(Costmap& master, int min_i, int min_j, int max_i, int max_j) override;
  void matchSize(const Costmap& master) override;
  //! Keeps the map (it is static) and repaints it on the next cycle.
  void reset() override;

private:
  mutable std::mutex mutex_;
  StaticLayerParams params_;
  Costmap map_;  // costs in the map's geometry
  bool has_map_ = false;
  bool has_updated_data_ = false;
  bool master_aligned_ = false;  // master has exactly the map's geometry
  double tf_x_ = 0.0, tf_y_ = 0.0, tf_yaw_ = 0.0;  // costmap frame -> map frame
};

}  // namespace core
}  // namespace social_layer
