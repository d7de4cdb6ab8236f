// Inflation layer (ROS-free), costmap_2d's decay: lethal cells stay 254; cells within the inscribed
// radius of a lethal cell get 253; farther out, up to inflation_radius,
// cost = 252 * exp(-cost_scaling_factor * (d - r_inscribed)). Distances are between cell centres.
// Implementation: a precomputed (distance -> cost) kernel stamped with max around every lethal cell
// that borders a non-lethal one, which equals costmap_2d's nearest-obstacle value exactly.
#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

#include "social_layer/core/layer.h"

namespace social_layer
{
namespace core
{
struct InflationLayerParams
{
  double inflation_radius = 0.55;  // m, > 0
  double cost_scaling_factor = 10.0;  // 1/m, >= 0
  bool inflate_unknown = false;  // also write inflation costs into NO_INFORMATION cells
  //! @throws std::invalid_argument naming the parameter.
  void validate() const;
};

class InflationLayer : public Layer
{
public:
  explicit InflationLayer(const InflationLayerParams& params);

  void setParams(const InflationLayerParams& params);
  InflationLayerParams params() const;

  //! costmap_2d's computeCost for a distance in cells (needs the resolution set by matchSize).
  std::uint8_t computeCost(double distance_cells) const;

  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                    double* max_x, double* max_y) override;
  void updateCosts(Costmap& master, int min_i, int min_j, int max_i, int max_j) override;
  void matchSize(const Costmap& master) override;
  void onFootprintChanged(const Footprint& footprint) override;

private:
  void rebuildKernel();

  mutable std::mutex mutex_;
  InflationLayerParams params_;
  double resolution_ = 0.05;
  double inscribed_radius_ = 0.0;
  int cell_radius_ = 0;
  std::vector<std::uint8_t> kernel_;  // (2R+1)^2 costs, 0 outside the radius
  bool need_reinflation_ = true;
};

}  // namespace core
}  // namespace social_layer
