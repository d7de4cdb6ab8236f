// Cost values of a costmap cell, exactly costmap_2d's (costmap_2d/cost_values.h).
#pragma once

#include <cstdint>

namespace social_layer
{
namespace costs
{
constexpr std::uint8_t FREE_SPACE = 0;
//! Highest cost a non-obstacle cell may carry (personal space, inflation decay).
constexpr std::uint8_t MAX_NON_OBSTACLE = 252;
//! The robot centre here puts the footprint into an obstacle (inflation within the inscribed radius).
constexpr std::uint8_t INSCRIBED_INFLATED_OBSTACLE = 253;
constexpr std::uint8_t LETHAL_OBSTACLE = 254;
constexpr std::uint8_t NO_INFORMATION = 255;
}  // namespace costs
}  // namespace social_layer
