// Global planner: A* over the global layered costmap's cost grid (8-connected), for the robot's centre:
// cells >= 253 are blocked (NO_INFORMATION too unless allow_unknown) - costmap_2d's convention, the
// inflation holds the robot's inscribed radius, so a 0.4 m round robot plans through a 0.85 m door; every step costs its length times
// (neutral_cost + cost_factor * cost) / neutral_cost, so the route keeps away from inflation and -
// since the social layer is part of the global costmap - from people. Also the replanning trigger:
// a path is blocked once any of its remaining cells became lethal or inscribed.
#pragma once

#include <string>
#include <vector>

#include "dwa_social/core/global_path.h"
#include "social_layer/core/grid_view.h"

namespace dwa_social
{
namespace core
{
struct GlobalPlannerParams
{
  double neutral_cost = 50.0;  // cost of a free step, > 0
  double cost_factor = 0.8;  // weight of the cell cost (0..252) relative to neutral_cost, >= 0
  bool allow_unknown = false;  // plan through NO_INFORMATION cells
  //! Straighten the grid path where that costs no more (core::shortcutPath, path_shortcut.h).
  bool shortcut_path = true;
  //! @throws std::invalid_argument naming the parameter.
  void validate() const;
};

struct GlobalPlan
{
  bool ok = false;
  std::string reason;  // why no path (start/goal off the map, goal blocked, unreachable)
  Path2 path;  // world (costmap frame), m, start ... goal (cell centres or, shortcut, about a cell apart; goal exact)
  double cost = 0.0;  // cost of `path` (m-equivalent): the A* cost, or pathCost() of the shortcut path
  std::size_t expanded = 0;  // cells expanded
};

class GlobalPlanner
{
public:
  explicit GlobalPlanner(const GlobalPlannerParams& params);
  void setParams(const GlobalPlannerParams& params);
  const GlobalPlannerParams& params() const { return params_; }

  //! Plan from (sx, sy) to (gx, gy) (m, costmap frame). The start cell may be inscribed (the robot is
  //! where it is); the goal cell must be traversable.
  GlobalPlan makePlan(const social_layer::core::GridView& grid, double sx, double sy, double gx, double gy);

  //! Is the path blocked (some vertex at or after `from` on a cell >= 253, or unknown when not
  //! allowed)? Vertices off the grid are ignored.
  bool isBlocked(const social_layer::core::GridView& grid, const Path2& path, std::size_t from = 0) const;

  //! Cost of following `path` from vertex `from` on `grid`, in the units of GlobalPlan::cost (the same
  //! step cost as the search: length x (neutral_cost + cost_factor x cell cost) / neutral_cost, m);
  //! +inf when a vertex after `from` is not traversable. Vertices off the grid cost a free step.
  //! Lets a replan policy compare the plan it follows with a new one on the same costmap.
  double pathCost(const social_layer::core::GridView& grid, const Path2& path, std::size_t from = 0) const;

private:
  bool traversable(std::uint8_t cost) const;

  GlobalPlannerParams params_;
  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<unsigned> closed_stamp_;
  unsigned stamp_ = 0;
};

}  // namespace core
}  // namespace dwa_social
