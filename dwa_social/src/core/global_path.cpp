#include "dwa_social/core/global_path.h"

#include <cmath>
#include <limits>

namespace dwa_social
{
namespace core
{
std::size_t nearestVertex(const Path2& path, double x, double y)
{
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    const double dx = path[i].x - x, dy = path[i].y - y;
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_d2)
    {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

social_layer::core::Point2 pointAlong(const Path2& path, std::size_t from, double distance)
{
  if (from >= path.size())
    return path.back();
  double left = distance;
  for (std::size_t i = from; i + 1 < path.size(); ++i)
  {
    const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y;
    const double len = std::hypot(dx, dy);
    if (len >= left && len > 0.0)
    {
      const double t = left / len;
      return social_layer::core::Point2{ path[i].x + t * dx, path[i].y + t * dy };
    }
    left -= len;
  }
  return path.back();
}

double lengthLeft(const Path2& path, std::size_t from, double x, double y, const social_layer::core::Point2& goal)
{
  if (path.empty() || from >= path.size())
    return std::hypot(goal.x - x, goal.y - y);
  double left = std::hypot(path[from].x - x, path[from].y - y);
  for (std::size_t i = from; i + 1 < path.size(); ++i)
    left += std::hypot(path[i + 1].x - path[i].x, path[i + 1].y - path[i].y);
  return left;
}

double distanceToPath(const Path2& path, double x, double y)
{
  if (path.empty())
    return std::numeric_limits<double>::infinity();
  double best = std::hypot(path[0].x - x, path[0].y - y);
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
  {
    const double ax = path[i].x, ay = path[i].y;
    const double dx = path[i + 1].x - ax, dy = path[i + 1].y - ay;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0.0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0.0;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    best = std::min(best, std::hypot(ax + t * dx - x, ay + t * dy - y));
  }
  return best;
}

}  // namespace core
}  // namespace dwa_social
