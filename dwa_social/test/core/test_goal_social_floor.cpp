// A goal inside a standing person's personal space (handing something over, a person beside the goal):
// the goal's own social cost is the floor of the social terms (CostmapView::setSocialFloor, and per person
// in predicted_social), so the robot drives to it instead of circling the person at the zone's edge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "scenario_world.h"

using dwa_social::core::Pose2;

TEST(Scenario, AGoalInsideAStandingPersonsPersonalSpaceIsReachedNotCircled)
{
  using scenario::World;
  for (const double offset : { 0.9, 1.1, 1.3 })  // person to goal, m (the zone's cutoff is ~1.27 m)
    for (const double start_y : { 1.0, 5.0 })
    {
      World world({}, true, 6.0, 0.35);
      world.predictPeople(true);
      auto params = World::plannerParams();
      params.limits.max_vel_theta = 1.0;  // the navigator's limits
      params.limits.acc_lim_x = params.limits.decel_lim_x = 1.0;
      params.limits.acc_lim_theta = params.limits.decel_lim_theta = 2.0;
      const Pose2 start{ 0.5, start_y, 0.0 }, goal{ 3.5, 3.0, 0.0 };
      const social_layer::core::PersonState person{ goal.x - offset, goal.y, 0.0, 0.0 };
      const scenario::Outcome out =
          world.run(start, goal, 30.0, [&](double) { return std::vector<social_layer::core::PersonState>{ person }; },
                    params);
      double path = 0.0;
      for (std::size_t k = 1; k < out.poses.size(); ++k)
        path += std::hypot(out.poses[k].x - out.poses[k - 1].x, out.poses[k].y - out.poses[k - 1].y);
      const double straight = std::hypot(goal.x - start.x, goal.y - start.y);
      std::printf("person %.1f m from the goal, start y %.0f: reached %d after %.1f s, path %.2f m (straight %.2f)\n",
                  offset, start_y, out.reached, out.time, path, straight);
      EXPECT_TRUE(out.reached) << "offset " << offset << ", start y " << start_y;
      EXPECT_LT(path, 1.4 * straight) << "it circled the person (offset " << offset << ")";
      EXPECT_GT(out.min_person_distance, 0.25 + World::kRobotRadius) << "it touched the person";
    }
}
