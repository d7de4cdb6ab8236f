// Footprint cost queries along trajectories on any raw uint8 cost grid (social_layer::core::GridView:
// the project's own core::Costmap or, in the nav_core adapter, costmap_2d's char map, never copied).
// Per footprint the covered cell offsets are precomputed (per yaw bin for a polygon, one set for a
// round robot); per cycle one distance transform to the lethal cells gives obstacle clearance.
//
// Collision convention (costmap_2d / base_local_planner): the inflation layer already encodes the
// robot's inscribed radius (253 = the robot centre here puts the inscribed circle on an obstacle), so
// it must not be counted a second time under the footprint.
// - Round footprint (inscribed = circumscribed radius, to a quarter cell): only the centre cell
//   decides; it collides when it is LETHAL (254) or INSCRIBED (253), or NO_INFORMATION / off the grid
//   when unknown_is_lethal. Any cost under the rest of the footprint (253, even 254 at the discretised
//   rim) does not collide.
// - Polygon footprint: every cell under the footprint (filled interior and outline) collides when it
//   is LETHAL (254), or NO_INFORMATION / off the grid when unknown_is_lethal; 253 under a polygon does
//   not collide.
// Costs reported for a pose that does not collide: max_cost = highest cost under the footprint
// (unknown counted as free), may be 253 (and, for a round robot, 254 away from the centre). social =
// the cost the social critic sums: the centre cell's cost (below 253), or more where a cell under the
// footprint holds a cost below 253 that the inflation does not explain (a personal space). With an
// InflationModel (the inflation layer's parameters) a cell whose cost equals (+-1) the inflation decay
// of its distance to the nearest lethal cell is a wall halo: the inflation already accounts for the
// robot's radius in the centre cell's value, so reading it under the footprint again would count the
// radius twice (and make every pose near a wall, e.g. in a door, a huge social cost). Without a model
// every cost below 253 under the footprint counts (the previous behaviour).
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

//! costmap_2d's inflation decay: 254 on a lethal cell, 253 within inscribed_radius, then
//! 252 exp(-cost_scaling_factor (d - inscribed_radius)) out to ceil(inflation_radius / resolution) cells.
struct InflationModel
{
  double inscribed_radius = 0.0;  // m (the inflation layer's, i.e. the footprint's)
  double inflation_radius = 0.0;  // m; 0 = no model
  double cost_scaling_factor = 0.0;  // 1/m
  bool valid() const { return inflation_radius > 0.0; }
  bool operator==(const InflationModel& o) const
  {
    return inscribed_radius == o.inscribed_radius && inflation_radius == o.inflation_radius &&
           cost_scaling_factor == o.cost_scaling_factor;
  }
};

//! The footprint at one pose (see the convention above).
struct PoseCost
{
  std::uint8_t collision = 0;  // the cost that makes the pose collide (253 round centre, 254, 255); 0 = free
  std::uint8_t max_cost = 0;  // highest cost under the footprint (unknown as free); meaningful when free
  std::uint8_t social = 0;  // centre cost (< 253), or a higher non-inflation cost < 253 under the footprint
  bool colliding() const { return collision != 0; }
};

//! What the footprint meets along one trajectory (computed in one pass, shared by every critic).
struct FootprintStats
{
  bool collision = false;  // some pose (after the start) collides (PoseCost::colliding)
  std::size_t collision_index = 0;  // first colliding pose
  double collision_distance = 0.0;  // m, arc length to that pose (+inf when no collision)
  std::uint8_t collision_cost = 0;  // the cost that made it collide (253 round centre, 254, 255)
  std::uint8_t max_cost = 0;  // highest cost under the footprint of the non-colliding poses (may be 253)
  double social_cost = 0.0;  // cost * s: sum over poses of PoseCost::social * dt
  double min_clearance = 0.0;  // m, smallest distance footprint -> nearest lethal cell, capped by clearance_max
};

class CostmapView
{
public:
  //! @param unknown_is_lethal NO_INFORMATION cells and poses off the grid count as collisions.
  //! @param clearance_max m, clearance reported when no lethal cell is closer (Fox's "large constant").
  CostmapView(bool unknown_is_lethal = true, double clearance_max = 1.0);

  void setOptions(bool unknown_is_lethal, double clearance_max);
  //! Does the centre cell's wall halo (a cost the InflationModel explains) count as social cost? true
  //! (the default, as before): the centre cell's cost below 253 always counts; false: the centre is read
  //! like the rest of the footprint, only costs the inflation does not explain (a personal space). Without
  //! a valid InflationModel every cost counts either way.
  void setCountWallHalo(bool count) { count_wall_halo_ = count; }
  bool countWallHalo() const { return count_wall_halo_; }
  //! The robot footprint (robot frame, m). Offsets are rebuilt lazily when the resolution changes.
  void setFootprint(const sl::Footprint& footprint);
  const sl::Footprint& footprint() const { return footprint_; }
  //! The costmap's inflation (social cost: which costs under the footprint are wall halos); an invalid
  //! model (the default) counts every cost below 253. Cheap when unchanged.
  void setInflation(const InflationModel& inflation);
  const InflationModel& inflation() const { return inflation_; }

  //! Start of a control cycle: point at this cycle's grid (not copied; must outlive the queries) and
  //! recompute the obstacle distance transform and the per-cell social costs (so the social cost of
  //! cells away from the centre is the grid's at update(); collisions and max_cost read it live).
  void update(const sl::GridView& grid);
  const sl::GridView& grid() const { return grid_; }

  //! Highest cost under the footprint at `pose` (NO_INFORMATION off the grid or for a non-finite pose;
  //! unknown cells as free when !unknown_is_lethal). Raw: says nothing about collision by itself.
  std::uint8_t footprintCost(const Pose2& pose) const;
  //! Collision and costs of the footprint at `pose` under the convention above.
  PoseCost poseCost(const Pose2& pose) const;
  //! Does the footprint at `pose` collide (round: centre 253/254; polygon: 254 under it; unknown and
  //! off-grid per unknown_is_lethal; a non-finite pose always)?
  bool isColliding(const Pose2& pose) const { return poseCost(pose).colliding(); }
  //! Is the footprint treated as round (centre-cell collision check)? Valid after update().
  bool isRound() const { return round_; }
  //! m, distance from the footprint at `pose` to the nearest lethal cell, in [0, clearance_max].
  double clearance(const Pose2& pose) const;
  //! Social costs up to `floor` are not summed into FootprintStats::social_cost (each pose adds
  //! max(0, social - floor) dt): the planner sets the social cost of the goal itself, which the user chose
  //! (a goal inside someone's personal space, handing something over), so a way that goes no deeper into
  //! personal space than the goal costs nothing and the robot is not kept circling the goal. 0 = all.
  void setSocialFloor(std::uint8_t floor) { social_floor_ = floor; }
  std::uint8_t socialFloor() const { return social_floor_; }
  //! One pass over the trajectory's poses (pose 0, the robot now, is never a collision).
  void evaluate(const Trajectory& traj, FootprintStats& stats) const;

  //! Number of cells covered per yaw bin (tests, benchmark).
  std::size_t footprintCellCount() const { return offsets_.empty() ? 0 : offsets_[0].size(); }
  std::size_t yawBins() const { return offsets_.size(); }

private:
  void rebuildOffsets(double resolution);
  std::size_t yawBin(double theta) const;
  void rebuildSocialGrid();
  struct CellScan
  {
    std::uint8_t max_cost = 0;  // unknown left out
    std::uint8_t social = 0;  // highest of social_grid_
    bool lethal = false;
    bool unknown = false;  // NO_INFORMATION or off the grid
  };
  CellScan scanCells(int ci, int cj, std::size_t bin, bool flags) const;
  PoseCost cellPoseCost(int ci, int cj, std::size_t bin) const;

  bool unknown_is_lethal_;
  double clearance_max_;
  std::uint8_t social_floor_ = 0;
  bool count_wall_halo_ = true;
  sl::Footprint footprint_;
  bool have_footprint_ = false;
  double offsets_resolution_ = 0.0;
  struct Offset
  {
    int di;
    int dj;
  };
  std::vector<std::vector<Offset>> offsets_;  // [yaw bin][cell]
  struct Span  // a run of covered cells in one row: (di0 .. di0 + len - 1, dj)
  {
    int dj;
    int di0;
    int len;
  };
  std::vector<std::vector<Span>> spans_;  // [yaw bin], the same cells as offsets_ as row runs
  int reach_ = 0;  // cells, largest |di|, |dj| of any offset
  bool round_ = false;  // round footprint: collision decided by the centre cell alone
  sl::GridView grid_;
  InflationModel inflation_;
  std::vector<std::uint8_t> expected_;  // inflation cost by squared cell distance (valid model)
  double expected_resolution_ = 0.0;
  std::vector<std::uint8_t> social_grid_;  // per cell: its cost when < 253 and not a wall halo, else 0
  std::vector<std::uint8_t> seeds_;
  DistanceTransform obstacle_distance_;
};

}  // namespace core
}  // namespace dwa_social
