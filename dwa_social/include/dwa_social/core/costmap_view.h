// Footprint cost queries along trajectories on any raw uint8 cost grid (social_layer::core::GridView:
// the project's own core::Costmap or, in the nav_core adapter, costmap_2d's char map, never copied).
// Per footprint the covered cell offsets are precomputed (per yaw bin for a polygon, one set for a
// round robot); per cycle one distance transform to the lethal cells gives obstacle clearance.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dwa_social/core/distance_transform.h"
#include "dwa_social/core/trajectory.h"
#include "social_layer/core/footprint.h"
#include "social_layer/core/grid_view.h"

namespace dwa_social
{
namespace core
{
namespace sl = social_layer::core;

//! What the footprint meets along one trajectory (computed in one pass, shared by every critic).
struct FootprintStats
{
  bool collision = false;  // some pose (after the start) touches a cell >= 253 (or unknown/off-map if lethal)
  std::size_t collision_index = 0;  // first colliding pose
  double collision_distance = 0.0;  // m, arc length to that pose (+inf when no collision)
  std::uint8_t collision_cost = 0;  // the cost that made it collide (253, 254, 255)
  std::uint8_t max_cost = 0;  // highest non-colliding cost under the footprint
  double social_cost = 0.0;  // cost * s: sum over poses of the highest non-lethal cost under the footprint * dt
  double min_clearance = 0.0;  // m, smallest distance footprint -> nearest lethal cell, capped by clearance_max
};

class CostmapView
{
public:
  //! @param unknown_is_lethal NO_INFORMATION cells and poses off the grid count as collisions.
  //! @param clearance_max m, clearance reported when no lethal cell is closer (Fox's "large constant").
  CostmapView(bool unknown_is_lethal = true, double clearance_max = 1.0);

  void setOptions(bool unknown_is_lethal, double clearance_max);
  //! The robot footprint (robot frame, m). Offsets are rebuilt lazily when the resolution changes.
  void setFootprint(const sl::Footprint& footprint);
  const sl::Footprint& footprint() const { return footprint_; }

  //! Start of a control cycle: point at this cycle's grid (not copied; must outlive the queries) and
  //! recompute the obstacle distance transform.
  void update(const sl::GridView& grid);
  const sl::GridView& grid() const { return grid_; }

  //! Highest cost under the footprint at `pose` (NO_INFORMATION off the grid).
  std::uint8_t footprintCost(const Pose2& pose) const;
  //! Does this cost stop the robot (>= 253, or unknown when unknown_is_lethal)?
  bool isColliding(std::uint8_t cost) const;
  //! m, distance from the footprint at `pose` to the nearest lethal cell, in [0, clearance_max].
  double clearance(const Pose2& pose) const;
  //! One pass over the trajectory's poses (pose 0, the robot now, is never a collision).
  void evaluate(const Trajectory& traj, FootprintStats& stats) const;

  //! Number of cells covered per yaw bin (tests, benchmark).
  std::size_t footprintCellCount() const { return offsets_.empty() ? 0 : offsets_[0].size(); }
  std::size_t yawBins() const { return offsets_.size(); }

private:
  void rebuildOffsets(double resolution);
  std::size_t yawBin(double theta) const;
  std::uint8_t cellFootprintCost(int ci, int cj, std::size_t bin) const;

  bool unknown_is_lethal_;
  double clearance_max_;
  sl::Footprint footprint_;
  bool have_footprint_ = false;
  double offsets_resolution_ = 0.0;
  struct Offset
  {
    int di;
    int dj;
  };
  std::vector<std::vector<Offset>> offsets_;  // [yaw bin][cell]
  int reach_ = 0;  // cells, largest |di|, |dj| of any offset
  sl::GridView grid_;
  std::vector<std::uint8_t> seeds_;
  DistanceTransform obstacle_distance_;
};

}  // namespace core
}  // namespace dwa_social
