// Test fixture shared by the critics that read predicted people (predicted_social, passing): a
// circular footprint, a people list and the critic context pointing at both; robot at the origin.
#pragma once

#include <vector>

#include "dwa_social/core/costmap_view.h"
#include "dwa_social/core/critic.h"
#include "dwa_social/core/people_prediction.h"
#include "social_layer/core/footprint.h"

namespace dwa_social
{
namespace test
{
struct PeopleCriticFixture
{
  core::CostmapView view;
  std::vector<core::PredictedPerson> people;
  core::CriticContext ctx;
  explicit PeopleCriticFixture(double robot_radius = 0.2)
  {
    view.setFootprint(social_layer::core::makeCircularFootprint(robot_radius));
    ctx.view = &view;
    ctx.people = &people;
    ctx.robot = core::Pose2{ 0, 0, 0 };  // heading +x
    ctx.goal = core::Pose2{ 100, 0, 0 };  // far ahead: nobody's personal space reaches it (no social floor)
  }
};
}  // namespace test
}  // namespace dwa_social
