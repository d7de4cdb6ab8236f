// A core::GridView over a costmap_2d::Costmap2D's char map, in place (no copy): the one wrapping the
// costmap_2d adapters use (social_layer's Costmap2DSocialLayer, dwa_social's DWASocialPlannerROS).
// A template over the costmap type so it compiles (and is tested) without costmap_2d; the adapters
// instantiate it with costmap_2d::Costmap2D (getCharMap, getSizeInCellsX/Y, getResolution, getOriginX/Y).
// Hold the costmap's mutex while the view is used.
#pragma once

#include "social_layer/core/grid_view.h"

namespace social_layer
{
template <class Costmap2D>
core::GridView gridViewOf(Costmap2D& costmap)
{
  core::GridView view;
  view.data = costmap.getCharMap();
  view.size_x = costmap.getSizeInCellsX();
  view.size_y = costmap.getSizeInCellsY();
  view.resolution = costmap.getResolution();
  view.origin_x = costmap.getOriginX();
  view.origin_y = costmap.getOriginY();
  return view;
}

}  // namespace social_layer
