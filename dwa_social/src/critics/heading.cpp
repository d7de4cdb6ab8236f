#include "dwa_social/critics/heading.h"

#include <cmath>

namespace dwa_social
{
namespace critics
{
HeadingCritic::HeadingCritic(double weight, double carrot_distance)
  : Critic("heading", weight), carrot_distance_(carrot_distance)
{
}

void HeadingCritic::prepare(const core::CriticContext& ctx)
{
  target_ = social_layer::core::Point2{ ctx.goal.x, ctx.goal.y };
  if (ctx.plan != nullptr && !ctx.plan->empty())
  {
    const auto carrot = core::pointAlong(*ctx.plan, ctx.plan_nearest, carrot_distance_);
    const double d_goal = std::hypot(ctx.goal.x - ctx.robot.x, ctx.goal.y - ctx.robot.y);
    if (d_goal > carrot_distance_)
      target_ = carrot;
  }
}

core::CriticScore HeadingCritic::score(const core::Trajectory& traj, const core::FootprintStats&) const
{
  const core::Pose2& end = traj.poses.back();
  const double bearing = std::atan2(target_.y - end.y, target_.x - end.x);
  const double theta_g = std::fabs(std::remainder(bearing - end.theta, 2.0 * M_PI));  // [0, pi]
  return core::CriticScore::value(M_PI - theta_g);
}

}  // namespace critics
}  // namespace dwa_social
