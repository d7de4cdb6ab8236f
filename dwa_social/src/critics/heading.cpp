#include "dwa_social/critics/heading.h"

#include <cmath>

#include "dwa_social/core/visible_carrot.h"

namespace dwa_social
{
namespace critics
{
namespace
{
// rad in [0, pi]: angle between the heading of `pose` and the direction from it to `target`.
double angleToTarget(const core::Pose2& pose, const social_layer::core::Point2& target)
{
  const double bearing = std::atan2(target.y - pose.y, target.x - pose.x);
  return std::fabs(std::remainder(bearing - pose.theta, 2.0 * M_PI));
}

// m: nearer than this the direction to the target is not defined well enough to refuse anything.
constexpr double kMinRouteDistance = 0.05;
}  // namespace

HeadingCritic::HeadingCritic(double weight, double carrot_distance, bool line_of_sight, double max_angle)
  : Critic("heading", weight), carrot_distance_(carrot_distance), line_of_sight_(line_of_sight), max_angle_(max_angle)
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
  // The route's direction as seen from the robot, not from each trajectory's end: an end pose beside or
  // past a near goal sees the goal behind it, which is no turn away from the route.
  route_bearing_ = std::atan2(target_.y - ctx.robot.y, target_.x - ctx.robot.x);
  robot_angle_ = std::fabs(std::remainder(route_bearing_ - ctx.robot.theta, 2.0 * M_PI));
  route_defined_ = std::hypot(target_.x - ctx.robot.x, target_.y - ctx.robot.y) > kMinRouteDistance;
}

core::CriticScore HeadingCritic::score(const core::Trajectory& traj, const core::FootprintStats&) const
{
  const core::Pose2& end = traj.poses.back();
  if (max_angle_ > 0.0 && route_defined_ && traj.v > 0.0)
  {
    const double away = std::fabs(std::remainder(route_bearing_ - end.theta, 2.0 * M_PI));  // [0, pi]
    if (away > max_angle_ && away > robot_angle_)
      return core::CriticScore::reject(kRejectReason, away);
  }
  return core::CriticScore::value(M_PI - angleToTarget(end, target_));
}

}  // namespace critics
}  // namespace dwa_social
