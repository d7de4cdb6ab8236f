// A sensor observation for the obstacle layer: the sensor origin and the end points of its rays, in
// the costmap frame. Built from a planar laser scan with costmap_2d's NaN/inf rules.
#pragma once

#include <cstddef>
#include <vector>

#include "social_layer/core/footprint.h"

namespace social_layer
{
namespace core
{
struct Observation
{
  Point2 origin;  // sensor position, m, costmap frame
  std::vector<Point2> marking_points;  // returns that may mark obstacles (within obstacle_range)
  std::vector<Point2> clearing_points;  // ray ends to clear to (includes marking points and inf rays)
  double obstacle_range = 2.5;  // m, only points closer than this mark
  double raytrace_range = 3.0;  // m, rays clear at most this far
};

struct ScanConversionStats
{
  std::size_t valid = 0;  // finite returns in [range_min, range_max)
  std::size_t nan = 0;  // NaN: dropped
  std::size_t inf_clearing = 0;  // +inf turned into a clearing ray (inf_is_valid)
  std::size_t invalid = 0;  // out of range, -inf, or +inf without inf_is_valid: dropped
};

//! Planar scan -> observation. Beam k has angle angle_min + k * angle_increment in the sensor frame,
//! the sensor sits at (sensor_x, sensor_y, sensor_yaw) in the costmap frame. NaN is always dropped;
//! +inf with inf_is_valid clears the whole ray (to range_max) and never marks.
Observation scanToObservation(const std::vector<float>& ranges, double angle_min, double angle_increment,
                              double range_min, double range_max, bool inf_is_valid, double sensor_x,
                              double sensor_y, double sensor_yaw, double obstacle_range, double raytrace_range,
                              ScanConversionStats* stats = nullptr);

}  // namespace core
}  // namespace social_layer
