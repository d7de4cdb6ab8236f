// Test helper: a personal-space-like round Gaussian of cost painted onto a costmap.
#pragma once

#include <cmath>
#include <cstdint>

#include "social_layer/core/costmap.h"

namespace test
{
//! Every free (cost 0) cell whose centre is d from (cx, cy) gets amplitude x exp(-d^2 / (2 sigma^2))
//! (truncated to an integer) when that is >= cutoff; other cells are left as they are.
inline void paintGaussian(social_layer::core::Costmap& m, double cx, double cy, double amplitude, double sigma,
                          double cutoff = 10.0)
{
  const double res = m.resolution(), ox = m.originX(), oy = m.originY();
  for (unsigned i = 0; i < m.sizeX(); ++i)
    for (unsigned j = 0; j < m.sizeY(); ++j)
    {
      const double dx = ox + (i + 0.5) * res - cx, dy = oy + (j + 0.5) * res - cy;
      const double c = amplitude * std::exp(-(dx * dx + dy * dy) / (2.0 * sigma * sigma));
      if (c >= cutoff && m.getCost(i, j) == 0)
        m.setCost(i, j, static_cast<std::uint8_t>(c));
    }
}
}  // namespace test
