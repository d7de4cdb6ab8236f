#include "dwa_social/core/make_room.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dwa_social/core/path_shortcut.h"
#include "dwa_social/core/validation.h"
#include "social_layer/core/cost_values.h"

namespace dwa_social
{
namespace core
{
namespace
{
constexpr double kMinStep = 0.3;  // m
constexpr double kMinGain = 0.25;  // m farther from the nearest person than now

struct Point
{
  double x, y;
};

double nearest(const std::vector<Point>& people, double x, double y)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Point& p : people)
    best = std::min(best, std::hypot(p.x - x, p.y - y));
  return best;
}

//! The straight segment is drivable for a round robot's centre: both ends on the grid (so is all of it)
//! and no sample at or above INSCRIBED_INFLATED_OBSTACLE (unknown included): path_shortcut's segmentCost.
bool segmentFree(const social_layer::core::GridView& grid, double x0, double y0, double x1, double y1)
{
  unsigned i, j;
  if (!grid.worldToMap(x0, y0, i, j) || !grid.worldToMap(x1, y1, i, j))
    return false;
  PathCostModel model;
  model.traversable = [](std::uint8_t c) { return c < social_layer::costs::INSCRIBED_INFLATED_OBSTACLE; };
  return std::isfinite(segmentCost(grid, model, { x0, y0 }, { x1, y1 }));
}
}  // namespace

void MakeRoomParams::validate() const
{
  requireParam(after >= 0.0, "make_room_after", after, ">= 0 (s, 0 = never)");
  requireParam(distance > 0.0, "make_room_distance", distance, "> 0 (m)");
}

std::optional<Pose2> makeRoomTarget(const Pose2& robot, const std::vector<PredictedPerson>& people,
                                    const social_layer::core::GridView& grid, const MakeRoomParams& params,
                                    std::string* why)
{
  auto fail = [why](const char* text) -> std::optional<Pose2> {
    if (why)
      *why = text;
    return std::nullopt;
  };
  std::vector<Point> now;
  now.reserve(people.size());
  for (const PredictedPerson& p : people)
  {
    const social_layer::core::PersonState s = extrapolate(p.state, std::max(0.0, p.age));
    if (std::isfinite(s.x) && std::isfinite(s.y))
      now.push_back({ s.x, s.y });
  }
  if (!std::isfinite(robot.x) || !std::isfinite(robot.y) || grid.data == nullptr)
    return fail("no robot pose or grid");
  const Point* closest = nullptr;
  double d0 = std::numeric_limits<double>::infinity();
  for (const Point& p : now)
  {
    const double d = std::hypot(p.x - robot.x, p.y - robot.y);
    if (d < d0)
    {
      d0 = d;
      closest = &p;
    }
  }
  if (!(d0 < params.distance))
    return fail("nobody within make_room_distance");
  // Away from the nearest person (a person exactly on the robot's centre: straight back).
  const double away = d0 > 1e-6 ? std::atan2(robot.y - closest->y, robot.x - closest->x) : robot.theta + M_PI;
  const double step = std::max(kMinStep, params.distance - d0);
  std::optional<Pose2> best;
  double best_room = -std::numeric_limits<double>::infinity();
  for (int k : { 0, 1, -1, 2, -2, 3, -3 })
  {
    const double a = away + k * M_PI / 6.0;
    const double x = robot.x + step * std::cos(a), y = robot.y + step * std::sin(a);
    const double room = nearest(now, x, y);
    if (room < d0 + kMinGain || !segmentFree(grid, robot.x, robot.y, x, y))
      continue;
    if (room > best_room + 1e-9)  // ties keep the smaller rotation (tried first)
    {
      best_room = room;
      best = Pose2{ x, y, std::atan2(std::sin(a), std::cos(a)) };
    }
  }
  if (!best)
    return fail("no free direction away from the nearest person");
  return best;
}

}  // namespace core
}  // namespace dwa_social
