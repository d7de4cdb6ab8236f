#include "dwa_social/critics/predicted_social.h"

#include <algorithm>
#include <cmath>

namespace dwa_social
{
namespace critics
{
namespace sl = social_layer::core;

PredictedSocialCritic::PredictedSocialCritic(double weight, const core::PredictionParams& params)
  : Critic("predicted_social", weight)
{
  setParams(params);
}

void PredictedSocialCritic::setParams(const core::PredictionParams& params)
{
  params.validate();
  params_ = params;
  space_ = params.predictedPersonalSpace();
}

void PredictedSocialCritic::prepare(const core::CriticContext& ctx)
{
  people_.clear();
  robot_radius_ = ctx.view != nullptr ? ctx.view->footprint().circumscribed_radius : 0.0;
  const double reject = params_.tooCloseDistance(robot_radius_);
  reject_sq_ = reject * reject;
  if (weight() == 0.0 || ctx.people == nullptr)
    return;
  const sl::PersonalSpaceParams& ps = space_;
  for (const core::PredictedPerson& p : *ctx.people)
  {
    if (!core::predictable(p, params_.horizon))
      continue;
    const double reach = core::personalSpaceReach(p.state, ps, robot_radius_);
    // the person's cost at the goal (at the robot's circle point nearest them, as scored below)
    std::uint8_t floor = 0;
    sl::PersonState now;
    if (core::predictAt(p.state, std::max(0.0, p.age), 0.0, params_.horizon, now))
    {
      const double d_sq = (now.x - ctx.goal.x) * (now.x - ctx.goal.x) + (now.y - ctx.goal.y) * (now.y - ctx.goal.y);
      if (d_sq <= reach * reach)
        floor = costAtRobot(now, ctx.goal.x, ctx.goal.y, d_sq);
    }
    people_.push_back(Person{ p.state, std::max(0.0, p.age), reach * reach, floor });
  }
}

std::uint8_t PredictedSocialCritic::costAtRobot(const sl::PersonState& at, double x, double y, double d_sq) const
{
  const double d = std::sqrt(d_sq);
  const double s = d > robot_radius_ ? robot_radius_ / d : 1.0;
  return sl::personalSpaceCost(at, space_, x + s * (at.x - x), y + s * (at.y - y));
}

core::CriticScore PredictedSocialCritic::score(const core::Trajectory& traj, const core::FootprintStats&) const
{
  if (people_.empty())
    return core::CriticScore::value(0.0);
  // Standing still (turning in place at most) cannot bring the robot's circumscribed circle closer to
  // anybody: it is never rejected, only scored, so stopping to let a person pass is always possible.
  const bool in_place = std::fabs(traj.v) < kInPlaceSpeed;
  double sum = 0.0;
  for (std::size_t k = 1; k < traj.poses.size(); ++k)
  {
    const core::Pose2& q = traj.poses[k];
    const double t = traj.dt * static_cast<double>(k);
    std::uint8_t highest = 0;
    for (const Person& p : people_)
    {
      sl::PersonState at;
      if (!core::predictAt(p.state, p.age, t, params_.horizon, at))
        continue;
      const double dx = at.x - q.x, dy = at.y - q.y;
      const double d_sq = dx * dx + dy * dy;
      if (d_sq <= reject_sq_ && !in_place)
        return core::CriticScore::reject(kRejectReason, t);
      if (d_sq > p.reach_sq)
        continue;
      // (d > robot radius here unless in place and touching)
      const std::uint8_t cost = costAtRobot(at, q.x, q.y, d_sq);
      if (cost > p.floor)
        highest = std::max(highest, static_cast<std::uint8_t>(cost - p.floor));
    }
    sum += static_cast<double>(highest) * traj.dt;
  }
  return core::CriticScore::value(sum);
}

}  // namespace critics
}  // namespace dwa_social
