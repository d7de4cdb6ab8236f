// Test helper: paint a rectangle of one cost onto a costmap.
#pragma once

#include <cstdint>

#include "social_layer/core/costmap.h"

namespace test
{
//! Every cell whose centre lies in [x0, x1] x [y0, y1] (m) gets cost `c`.
inline void fillRect(social_layer::core::Costmap& m, double x0, double y0, double x1, double y1, std::uint8_t c)
{
  for (unsigned j = 0; j < m.sizeY(); ++j)
    for (unsigned i = 0; i < m.sizeX(); ++i)
    {
      double x, y;
      m.mapToWorld(i, j, x, y);
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1)
        m.setCost(i, j, c);
    }
}
}  // namespace test
