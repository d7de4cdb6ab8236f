#include "dwa_social/critics/passing_side.h"

#include <algorithm>
#include <cmath>

namespace dwa_social
{
namespace critics
{
namespace sl = social_layer::core;
namespace
{
constexpr double kOncomingCos = -0.5;  // cos 120 deg: the person walks against the robot's heading
// m/s: slower people (a standing person whose track velocity jitters) are not oncoming walkers
constexpr double kMinOncomingSpeed = 0.3;

// Is there `needed` (m) of room beside the person's line at (x, y), along the unit normal (nx, ny)? The
// robot centre stepped outwards a cell at a time (heading `theta`) must not collide anywhere on the way.
bool roomBeside(const dwa_social::core::CostmapView& view, double x, double y, double nx, double ny, double theta,
                double needed)
{
  const double step = view.grid().resolution;
  for (double d = 0.0; d <= needed + 1e-9; d += step)
    if (view.isColliding(dwa_social::core::Pose2{ x + d * nx, y + d * ny, theta }))
      return false;
  return true;
}
}  // namespace

PassingSideCritic::PassingSideCritic(double weight, double offset, double floor,
                                     const core::PredictionParams& prediction)
  : Critic("passing", weight)
{
  setParams(offset, floor, prediction);
}

void PassingSideCritic::setParams(double offset, double floor, const core::PredictionParams& prediction)
{
  offset_ = offset;
  floor_ = floor;
  prediction_ = prediction;
}

void PassingSideCritic::prepare(const core::CriticContext& ctx)
{
  people_.clear();
  if (weight() == 0.0 || ctx.people == nullptr)
    return;
  const double robot_radius = ctx.view != nullptr ? ctx.view->footprint().circumscribed_radius : 0.0;
  const sl::PersonalSpaceParams& ps = prediction_.personal_space;
  const double hx = std::cos(ctx.robot.theta), hy = std::sin(ctx.robot.theta);
  for (const core::PredictedPerson& p : *ctx.people)
  {
    if (!core::predictable(p, prediction_.horizon))
      continue;
    const double speed = std::hypot(p.state.vx, p.state.vy);
    if (speed < std::max(kMinOncomingSpeed, ps.static_speed_threshold))
      continue;
    const double c = p.state.vx / speed, s = p.state.vy / speed;
    const bool against = c * hx + s * hy < kOncomingCos;
    const bool ahead = (p.state.x - ctx.robot.x) * hx + (p.state.y - ctx.robot.y) * hy > 0.0;
    if (!against || !ahead)
      continue;
    const double reach = core::personalSpaceReach(p.state, ps, robot_radius);
    people_.push_back(Person{ p.state, std::max(0.0, p.age), c, s, reach * reach,
                              chooseSide(ctx, p.state, c, s, prediction_.tooCloseDistance(robot_radius)) });
  }
}

int PassingSideCritic::chooseSide(const core::CriticContext& ctx, const sl::PersonState& p, double c, double s,
                                  double needed) const
{
  if (ctx.view == nullptr || ctx.view->grid().data == nullptr || !(ctx.view->grid().resolution > 0.0))
    return 1;
  // The person's line level with the robot, and halfway there: where the two pass each other.
  const double along = (ctx.robot.x - p.x) * c + (ctx.robot.y - p.y) * s;  // > 0: the robot is ahead
  bool left = true, right = true;
  for (const double f : { 0.5, 1.0 })
  {
    const double x = p.x + f * along * c, y = p.y + f * along * s;
    left = left && roomBeside(*ctx.view, x, y, -s, c, ctx.robot.theta, needed);
    right = right && roomBeside(*ctx.view, x, y, s, -c, ctx.robot.theta, needed);
  }
  return left || !right ? 1 : -1;
}

core::CriticScore PassingSideCritic::score(const core::Trajectory& traj, const core::FootprintStats&) const
{
  if (people_.empty())
    return core::CriticScore::value(0.0);
  double sum = 0.0;
  for (std::size_t k = 1; k < traj.poses.size(); ++k)
  {
    const core::Pose2& q = traj.poses[k];
    const double t = traj.dt * static_cast<double>(k);
    double worst = 0.0;
    for (const Person& p : people_)
    {
      sl::PersonState at;
      if (!core::predictAt(p.state, p.age, t, prediction_.horizon, at))
        continue;
      const double dx = q.x - at.x, dy = q.y - at.y;
      if (dx * dx + dy * dy > p.reach_sq)
        continue;
      const double d_f = dx * p.c + dy * p.s;  // > 0: the pose is in front of the person
      if (d_f <= 0.0)
        continue;
      const double d_s = -dx * p.s + dy * p.c;  // > 0: the pose is to the person's left
      worst = std::max(worst, offset_ - p.side * d_s);
    }
    sum += worst * traj.dt;
  }
  return core::CriticScore::value(sum);
}

}  // namespace critics
}  // namespace dwa_social
