// The line-of-sight carrot: the heading's target on the global plan, as far along it as the robot can
// drive in a straight line.
//
// The heading critic aims at a carrot a fixed distance along the plan (base_local_planner's and DWB's
// look-ahead). Around a corner - a door's jamb the robot reaches at an angle - that point lies behind the
// corner: the straight line to it cuts the corner, so the best heading points into the jamb. The robot
// then stands facing it, every forward trajectory blocked or scored below standing, since turning onto
// the plan's way round loses heading (social_sim, fresh doorway worlds: doorway_37006 stood 25 s at a jamb
// and timed out in a rerun; doorway_31022). The visible carrot walks back along the plan from the
// fixed-distance carrot to the farthest point whose straight segment from the robot the footprint can
// follow without colliding (CostmapView's convention) and aims there: at a corner, the corner's plan
// point; in the open, the usual carrot.
#pragma once

#include <cstddef>

#include "dwa_social/core/costmap_view.h"
#include "dwa_social/core/global_path.h"
#include "dwa_social/core/trajectory.h"

namespace dwa_social
{
namespace core
{
//! Can the footprint follow the straight segment from `from` to `to` (facing along it) without a
//! collision? Poses every `step` m (> 0), `from` itself excluded; a zero-length segment is free.
bool straightLineFree(const CostmapView& view, const social_layer::core::Point2& from,
                      const social_layer::core::Point2& to, double step);

//! The farthest point within `distance` (m) along `plan` from vertex `from` (plan points every `step` m,
//! checked from the far end back) that straightLineFree reaches from the robot; pointAlong(plan, from,
//! distance) when none does (the robot sees no point of its plan: the old carrot). @pre !plan.empty()
social_layer::core::Point2 visibleCarrot(const Path2& plan, std::size_t from, double distance, const Pose2& robot,
                                         const CostmapView& view, double step);

}  // namespace core
}  // namespace dwa_social
