#include "dwa_social/core/visible_carrot.h"

#include <cmath>

namespace dwa_social
{
namespace core
{
bool straightLineFree(const CostmapView& view, const social_layer::core::Point2& from,
                      const social_layer::core::Point2& to, double step)
{
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double length = std::hypot(dx, dy);
  if (length <= 0.0)
    return true;
  const double theta = std::atan2(dy, dx);
  const int n = static_cast<int>(std::ceil(length / step));
  for (int k = 1; k <= n; ++k)
  {
    const double t = static_cast<double>(k) / n;
    if (view.isColliding(Pose2{ from.x + t * dx, from.y + t * dy, theta }))
      return false;
  }
  return true;
}

social_layer::core::Point2 visibleCarrot(const Path2& plan, std::size_t from, double distance, const Pose2& robot,
                                         const CostmapView& view, double step)
{
  const social_layer::core::Point2 carrot = pointAlong(plan, from, distance);
  const social_layer::core::Point2 at{ robot.x, robot.y };
  for (double d = distance; d > 0.0; d -= step)
  {
    const social_layer::core::Point2 p = d == distance ? carrot : pointAlong(plan, from, d);
    if (straightLineFree(view, at, p, step))
      return p;
  }
  const social_layer::core::Point2 first = pointAlong(plan, from, 0.0);
  return straightLineFree(view, at, first, step) ? first : carrot;
}

}  // namespace core
}  // namespace dwa_social
