// Test helper: an 8 x 8 m cost grid at 0.05 m, origin (-4, -4), free unless painted, seen through a
// social_layer::core::GridView (what CostmapView::update and makeRoomTarget read).
#pragma once

#include <cstdint>
#include <vector>

#include "social_layer/core/grid_view.h"

namespace dwa_social
{
namespace test
{
struct TestGrid
{
  std::vector<std::uint8_t> cells = std::vector<std::uint8_t>(160 * 160, 0);
  social_layer::core::GridView view()
  {
    social_layer::core::GridView g;
    g.data = cells.data();
    g.size_x = g.size_y = 160;
    g.resolution = 0.05;
    g.origin_x = g.origin_y = -4.0;
    return g;
  }
  //! Cells whose centre lies in the box [x0, x1] x [y0, y1] (m) get `cost`.
  void paint(double x0, double y0, double x1, double y1, std::uint8_t cost)
  {
    const social_layer::core::GridView g = view();
    for (unsigned j = 0; j < g.size_y; ++j)
      for (unsigned i = 0; i < g.size_x; ++i)
      {
        double x, y;
        g.mapToWorld(static_cast<int>(i), static_cast<int>(j), x, y);
        if (x >= x0 && x <= x1 && y >= y0 && y <= y1)
          cells[g.index(i, j)] = cost;
      }
  }
};
}  // namespace test
}  // namespace dwa_social
