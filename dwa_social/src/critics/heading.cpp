#include "dwa_social/critics/heading.h"

#include <cmath>

#include "dwa_social/core/visible_carrot.h"

namespace dwa_social
{
namespace critics
{
HeadingCritic::HeadingCritic(double weight, double carrot_distance, bool line_of_sight)
  : Critic("heading", weight), carrot_distance_(carrot_distance), line_of_sight_(line_of_sight)
{
}

void HeadingCritic::prepare(const core::CriticContext& ctx)
{
  target_ = social_layer::core::Point2{ ctx.goal.x, ctx.goal.y };
  if (ctx.plan != nullptr && !ctx.plan->empty())
  {
    // (the visibility check every half cell of the local costmap)
    const auto carrot = line_of_sight_ && ctx.view != nullptr && ctx.view->grid().resolution > 0.0 ?
                            core::visibleCarrot(*ctx.plan, ctx.plan_nearest, carrot_distance_, ctx.robot, *ctx.view,
                                                0.5 * ctx.view->grid().resolution) :
                            core::pointAlong(*ctx.plan, ctx.plan_nearest, carrot_distance_);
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
