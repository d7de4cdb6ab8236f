// Any-angle post-processing of the global planner's grid path ("string pulling" with the planner's own
// cost). An 8-connected A* path is one of many equal-cost staircase paths: it changes lane at 45 deg,
// runs straight, and turns back at the last moment (at a person, at the goal). A robot following it
// turns left, straightens, turns right, straightens again - each a sign flip of w - where a straight
// diagonal would do. The shortcut replaces runs of the path by straight segments when the segment
// crosses no cell the search could not enter and costs no more than the run it replaces, with the
// search's step cost (length x (neutral_cost + cost_factor x cell cost) / neutral_cost). So it never
// trades a personal space or an inflation halo for length beyond what the A* itself would accept; in
// free space it removes the staircase. The result is resampled at the grid resolution so the replan
// policy, the blocked-route test and the path critic see a vertex per cell, as before.
#pragma once

#include <cstdint>
#include <functional>

#include "dwa_social/core/global_path.h"
#include "social_layer/core/grid_view.h"

namespace dwa_social
{
namespace core
{
struct PathCostModel
{
  double neutral_cost = 50.0;  // cost of a free step, > 0
  double cost_factor = 0.8;  // weight of the cell cost, >= 0
  //! Can the robot's centre be in a cell of this cost? (the planner's rule: < 253, unknown if allowed)
  std::function<bool(std::uint8_t)> traversable;
};

//! Cost of the straight segment a -> b sampled every half cell (+inf when a sample is not traversable);
//! samples off the grid cost a free step.
double segmentCost(const social_layer::core::GridView& grid, const PathCostModel& model,
                   const social_layer::core::Point2& a, const social_layer::core::Point2& b);

//! The shortcut path (see the header comment): same first and last point, vertices about one
//! resolution apart. Paths of fewer than 3 vertices are returned as they are.
Path2 shortcutPath(const social_layer::core::GridView& grid, const PathCostModel& model, const Path2& path);

}  // namespace core
}  // namespace dwa_social
