// Cost -> nav_msgs/OccupancyGrid value, costmap_2d's publisher table: 0 -> 0, 253 -> 99, 254 -> 100,
// 255 -> -1, c in 1..252 -> 1 + 97 (c - 1) / 251 (integer arithmetic).
#pragma once

#include <cstdint>

namespace social_layer
{
namespace core
{
inline std::int8_t costToOccupancy(std::uint8_t cost)
{
  if (cost == 0)
    return 0;
  if (cost == 253)
    return 99;
  if (cost == 254)
    return 100;
  if (cost == 255)
    return -1;
  return static_cast<std::int8_t>(1 + (97 * (cost - 1)) / 251);
}

}  // namespace core
}  // namespace social_layer
