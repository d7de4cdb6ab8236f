// Laser scan -> obstacle-layer observation (see observation.h).
#include "social_layer/core/observation.h"

#include <cmath>

namespace social_layer
{
namespace core
{
Observation scanToObservation(const std::vector<float>& ranges, double angle_min, double angle_increment,
                              double range_min, double range_max, bool inf_is_valid, double sensor_x,
                              double sensor_y, double sensor_yaw, double obstacle_range, double raytrace_range,
                              ScanConversionStats* stats)
{
  Observation obs;
  obs.origin = { sensor_x, sensor_y };
  obs.obstacle_range = obstacle_range;
  obs.raytrace_range = raytrace_range;
  obs.marking_points.reserve(ranges.size());
  obs.clearing_points.reserve(ranges.size());
  ScanConversionStats local;
  for (std::size_t k = 0; k < ranges.size(); ++k)
  {
    const double r = ranges[k];
    const double a = sensor_yaw + angle_min + static_cast<double>(k) * angle_increment;
    if (std::isnan(r))
    {
      ++local.nan;
      continue;
    }
    if (std::isinf(r))
    {
      if (r > 0 && inf_is_valid && std::isfinite(range_max))
      {
        // costmap_2d replaces +inf by range_max - epsilon: "nothing up to the sensor's reach".
        const double rr = range_max - 1e-3;
        obs.clearing_points.push_back({ sensor_x + rr * std::cos(a), sensor_y + rr * std::sin(a) });
        ++local.inf_clearing;
      }
      else
      {
        ++local.invalid;
      }
      continue;
    }
    if (r < range_min || r >= range_max)
    {
      ++local.invalid;
      continue;
    }
    const Point2 p{ sensor_x + r * std::cos(a), sensor_y + r * std::sin(a) };
    obs.clearing_points.push_back(p);
    obs.marking_points.push_back(p);
    ++local.valid;
  }
  if (stats)
    *stats = local;
  return obs;
}

}  // namespace core
}  // namespace social_layer
