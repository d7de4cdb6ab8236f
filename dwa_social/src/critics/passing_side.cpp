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
    people_.push_back(Person{ p.state, std::max(0.0, p.age), c, s, reach * reach });
  }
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
      worst = std::max(worst, offset_ - d_s);
    }
    sum += worst * traj.dt;
  }
  return core::CriticScore::value(sum);
}

}  // namespace critics
}  // namespace dwa_social
