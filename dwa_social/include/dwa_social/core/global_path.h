// The global plan as the local planner sees it: a polyline in the local costmap's frame, the point
// nearest to the robot, and the "carrot" a fixed distance further along it.
#pragma once

#include <cstddef>
#include <vector>

#include "social_layer/core/footprint.h"

namespace dwa_social
{
namespace core
{
using Path2 = std::vector<social_layer::core::Point2>;

//! Index of the path vertex nearest to (x, y) (0 for an empty path).
std::size_t nearestVertex(const Path2& path, double x, double y);

//! The point `distance` (m) along the path from vertex `from` (the last vertex when the path is
//! shorter). @pre !path.empty()
social_layer::core::Point2 pointAlong(const Path2& path, std::size_t from, double distance);

//! Length (m) left to the goal from (x, y) along the path: to vertex `from`, then along the path
//! to its end (the straight distance to `goal` for an empty path).
double lengthLeft(const Path2& path, std::size_t from, double x, double y, const social_layer::core::Point2& goal);

//! Distance (m) from (x, y) to the polyline (inf for an empty path).
double distanceToPath(const Path2& path, double x, double y);

}  // namespace core
}  // namespace dwa_social
