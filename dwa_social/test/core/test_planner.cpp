// The DWA planner on hand-made grids: lethal trajectories rejected with the critic's name, the best
// command heads for the goal, goal handling (tolerances, rotate in place) and "no admissible
// trajectory" as a zero command with a reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cost_blob.h"
#include "dwa_social/core/planner.h"
#include "social_layer/core/cost_values.h"
#include "social_layer/core/costmap.h"
#include "paint_rect.h"

using namespace dwa_social::core;
namespace costs = social_layer::costs;
using social_layer::core::Costmap;
using test::fillRect;

namespace
{
PlannerParams params()
{
  PlannerParams p;
  p.limits.max_vel_x = 0.5;
  p.limits.acc_lim_x = 2.5;
  p.limits.acc_lim_theta = 3.2;
  return p;
}

Planner makePlanner(const PlannerParams& p = params())
{
  Planner planner(p);
  planner.setFootprint(social_layer::core::makeCircularFootprint(0.2));
  return planner;
}

}  // namespace

TEST(Planner, DrivesTowardsAGoalAhead)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  Planner planner = makePlanner();
  planner.setGoal(Pose2{ 4.0, 2.5, 0.0 });
  const PlanResult r = planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.3, 0.0, m.view());
  EXPECT_EQ(r.status, PlanStatus::kFollowing);
  EXPECT_GT(r.v, 0.3);  // speeds up
  EXPECT_NEAR(r.w, 0.0, 0.2);
  EXPECT_EQ(planner.candidateCount(), 6u * 20u);
  EXPECT_EQ(planner.table().best(), r.best);
}

TEST(Planner, TurnsTowardsAGoalToTheLeft)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  Planner planner = makePlanner();
  planner.setGoal(Pose2{ 1.0, 4.5, M_PI / 2 });
  const PlanResult r = planner.computeVelocityCommands(Pose2{ 1.0, 1.0, 0.0 }, 0.0, 0.0, m.view());
  EXPECT_EQ(r.status, PlanStatus::kFollowing);
  EXPECT_GT(r.w, 0.0);
}

// The wall is painted as the inflation layer would (254, then 253 out to the robot's inscribed radius):
// a round robot is point-checked against 253/254 at its centre (costmap_2d's convention), so the
// rejections name the 253 band 0.15 m ahead. (Before, a bare lethal wall was enough because every
// cell under the footprint was checked, which counted the radius twice in inflated costmaps.)
TEST(Planner, RejectsLethalTrajectoriesNamingTheFootprintCheck)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  fillRect(m, 1.15, 0.0, 1.35, 5.0, costs::INSCRIBED_INFLATED_OBSTACLE);  // inscribed band 0.15 m ahead
  fillRect(m, 1.35, 0.0, 1.5, 5.0, costs::LETHAL_OBSTACLE);  // a wall 0.35 m ahead
  Planner planner = makePlanner();
  planner.setGoal(Pose2{ 4.0, 2.5, 0.0 });
  const PlanResult r = planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.5, 0.0, m.view());
  std::size_t footprint = 0;
  for (std::size_t i = 0; i < planner.candidateCount(); ++i)
    if (planner.table().rejected(i) && std::string(planner.table().rejection(i).critic) == "footprint")
    {
      ++footprint;
      EXPECT_NE(planner.table().rejection(i).describe().find("253"), std::string::npos);
      EXPECT_LE(planner.table().rejection(i).value, 0.35 - 0.2 + 0.05);
    }
  EXPECT_GT(footprint, 0u);
  if (r.best >= 0)
  {
    // whatever it chose does not touch the wall within the horizon
    const Trajectory& t = planner.candidates()[static_cast<std::size_t>(r.best)];
    for (const Pose2& p : t.poses)
      EXPECT_LT(p.x, 1.35 - 0.2);
  }
}

// The navigator's log line for a robot that stands while following: the moving candidates' rejections by
// critic, and the best admissible moving one against the best. Facing a wall 0.2 m beyond the inscribed
// band, most moving trajectories hit the band; a free grid rejects none.
TEST(Planner, DescribeStandstillCountsTheRejectedMovingTrajectoriesByCritic)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  fillRect(m, 1.15, 0.0, 1.35, 5.0, costs::INSCRIBED_INFLATED_OBSTACLE);
  fillRect(m, 1.35, 0.0, 1.5, 5.0, costs::LETHAL_OBSTACLE);
  Planner planner = makePlanner();
  planner.setGoal(Pose2{ 4.0, 2.5, 0.0 });
  planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.0, 0.0, m.view());
  std::size_t moving = 0, rejected = 0;
  for (std::size_t i = 0; i < planner.candidateCount(); ++i)
    if (std::fabs(planner.candidates()[i].v) >= 0.05)
    {
      ++moving;
      rejected += planner.table().rejected(i) ? 1 : 0;
    }
  ASSERT_GT(rejected, 0u);
  const std::string d = planner.describeStandstill(0.05);
  EXPECT_NE(d.find("moving: " + std::to_string(rejected) + " of " + std::to_string(moving) + " rejected"),
            std::string::npos)
      << d;
  EXPECT_NE(d.find("footprint x"), std::string::npos) << d;

  Costmap free_grid(100, 100, 0.05, 0.0, 0.0);
  planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.3, 0.0, free_grid.view());
  const std::string f = planner.describeStandstill(0.05);
  EXPECT_NE(f.find("moving: 0 of "), std::string::npos) << f;
  EXPECT_EQ(f.find("rejected ("), std::string::npos) << f;  // no rejection list
  // driving on is the best here, so it is the only candidate described, with its critics' contributions
  EXPECT_NE(f.find("best moving v "), std::string::npos) << f;
  EXPECT_NE(f.find("velocity +"), std::string::npos) << f;
  EXPECT_EQ(f.find("< best"), std::string::npos) << f;
}

namespace
{
//! s of standing (v = 0 every cycle, the robot held in place) until the planner first commands v >= 0.05
//! m/s, or a negative number after `limit` s. Each cycle gets the same grid and robot state.
double secondsUntilItDrives(Planner& planner, const Costmap& m, const Pose2& robot, double limit)
{
  const double dt = planner.params().control_period;
  for (int k = 0; k * dt < limit; ++k)
  {
    const PlanResult r = planner.computeVelocityCommands(robot, 0.0, 0.0, m.view());
    if (r.status == PlanStatus::kFollowing && r.v >= 0.05)
      return k * dt;
  }
  return -1.0;
}

// A wall at x in [1.6, 1.7] with a 1.1 m door (y in [2.2, 3.3]), its inscribed band; a person (round
// Gaussian: amplitude 250, sigma 0.6 m, drawn where >= 100) at (1.45, 3.0) before the door's upper half.
Costmap doorBesideAPerson()
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  fillRect(m, 1.4, 0.0, 1.9, 2.4, costs::INSCRIBED_INFLATED_OBSTACLE);
  fillRect(m, 1.4, 3.1, 1.9, 5.0, costs::INSCRIBED_INFLATED_OBSTACLE);
  fillRect(m, 1.6, 0.0, 1.7, 2.2, costs::LETHAL_OBSTACLE);
  fillRect(m, 1.6, 3.3, 1.7, 5.0, costs::LETHAL_OBSTACLE);
  test::paintGaussian(m, 1.45, 3.0, 250.0, 0.6, 100.0);
  return m;
}
// The robot 0.95 m from him, facing the door's lower half, where the plan goes through to the goal.
const Pose2 kBeforeTheDoor{ 0.795, 2.182, std::atan2(2.6 - 2.182, 1.65 - 0.795) };
const Pose2 kThroughTheDoor{ 4.0, 2.75, 0.0 };
Path2 planThroughTheDoor()
{
  return Path2{ { kBeforeTheDoor.x, kBeforeTheDoor.y }, { 1.65, 2.6 }, { kThroughTheDoor.x, kThroughTheDoor.y } };
}
}  // namespace

// The stall relaxation's floor (session 12, doorway tuning worlds 23021, 23029, 31002, 31012 of social_sim):
// a robot stands before a door, just outside the personal space of a person beside it. Every moving
// trajectory enters that space; the social term is normalised by the largest among the candidates, so
// whatever the relaxation does to the costs the fastest moving trajectory's term stays -1 x its weight,
// and only the weight (8 x scale) falls. At the old floor x0.125 that is -1.0 against the velocity
// term's +1.0, and creeping at 0.02 m/s (counted as standing) keeps winning: the robot never drives on
// (40 s here; 45 s in social_sim until the time limit). Two halvings more (the default 0.03125) and it
// drives after 20 s. Held in place: the planner gets the same state every cycle.
TEST(Planner, StallRelaxationFloorLetsARobotStandingAtADoorBesideAPersonDriveOn)
{
  const Costmap m = doorBesideAPerson();
  const Pose2 robot = kBeforeTheDoor;
  PlannerParams p = params();
  p.limits.acc_lim_x = 1.0;  // from standstill the window reaches 0.1 m/s
  ASSERT_DOUBLE_EQ(p.stall.min_scale, 0.03125) << "the default floor";
  PlannerParams old_floor = p;
  old_floor.stall.min_scale = 0.125;
  Planner a = makePlanner(old_floor), b = makePlanner(p);
  for (Planner* planner : { &a, &b })
  {
    planner->setGoal(kThroughTheDoor);
    planner->setPlan(planThroughTheDoor());
  }
  const double t_old = secondsUntilItDrives(a, m, robot, 40.0);
  const std::string why_old = a.describeStandstill(0.05);
  const double t_new = secondsUntilItDrives(b, m, robot, 40.0);
  std::printf("drives on after %.1f s (floor 0.125; -1 = not within 40 s: %s) / %.1f s (floor 0.03125)\n", t_old,
              why_old.c_str(), t_new);
  EXPECT_LT(t_old, 0.0) << "scenario sanity: at the old floor the robot should keep standing";
  EXPECT_DOUBLE_EQ(a.socialScale(), 0.125);
  ASSERT_GE(t_new, 0.0) << "still standing at the default floor";
  EXPECT_GE(t_new, 15.0) << "it drove before the relaxation passed the old floor: the scenario does not test the floor";
}

// The host's log line for the stall relaxation (Planner::takeLogNotes): once per change of the
// social weights' scale, not every cycle; a new goal restores the weights without a line.
TEST(Planner, RelaxationNoteSaysOnceWhenTheSocialWeightsChange)
{
  const Costmap m = doorBesideAPerson();
  const Pose2 robot = kBeforeTheDoor;
  PlannerParams p = params();
  p.limits.acc_lim_x = 1.0;
  Planner planner = makePlanner(p);
  planner.setGoal(kThroughTheDoor);
  planner.setPlan(planThroughTheDoor());
  std::vector<std::pair<double, std::string>> notes;
  for (int k = 0; k < 110; ++k)  // 11 s held in place
  {
    planner.computeVelocityCommands(robot, 0.0, 0.0, m.view());
    for (const std::string& note : planner.takeLogNotes())
      notes.emplace_back(k * 0.1, note);
    EXPECT_TRUE(planner.takeLogNotes().empty()) << "a note is taken once";
  }
  for (const auto& n : notes)
    std::printf("%.1f s: %s\n", n.first, n.second.c_str());
  ASSERT_EQ(notes.size(), 2u) << "one line per halving (after 5 and 10 s)";
  EXPECT_NEAR(notes[0].first, 5.0, 0.15);
  EXPECT_NE(notes[0].second.find("x0.5 (were x1)"), std::string::npos) << notes[0].second;
  EXPECT_NE(notes[0].second.find("stood"), std::string::npos) << notes[0].second;
  EXPECT_NE(notes[1].second.find("x0.25 (were x0.5)"), std::string::npos) << notes[1].second;
  planner.setGoal(kThroughTheDoor);
  EXPECT_TRUE(planner.takeLogNotes().empty());
  EXPECT_DOUBLE_EQ(planner.socialScale(), 1.0);
}

TEST(Planner, NoAdmissibleTrajectoryGivesZeroCommandWithReason)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0, costs::INSCRIBED_INFLATED_OBSTACLE);
  Planner planner = makePlanner();
  planner.setGoal(Pose2{ 4.0, 2.5, 0.0 });
  const PlanResult r = planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.2, 0.0, m.view());
  EXPECT_EQ(r.status, PlanStatus::kNoAdmissibleTrajectory);
  EXPECT_TRUE(r.zero());
  EXPECT_EQ(r.best, -1);
  EXPECT_NE(r.reason.find("footprint"), std::string::npos);
  EXPECT_NE(r.reason.find("rejected"), std::string::npos);
}

TEST(Planner, EverythingRejectedWithAPersonCloseByMeansWaitingNotFailure)
{
  // The same blocked grid, but a tracked person stands 1.0 m ahead (within yield_distance 2 m): the
  // planner stops and waits (a valid zero command), it does not report a failure.
  Costmap m(100, 100, 0.05, 0.0, 0.0, costs::INSCRIBED_INFLATED_OBSTACLE);
  Planner planner = makePlanner();
  planner.setGoal(Pose2{ 4.0, 2.5, 0.0 });
  planner.setPeople({ PredictedPerson{ social_layer::core::PersonState{ 2.0, 2.5, 0.0, 0.0 }, 0.0 } });
  const PlanResult r = planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.2, 0.0, m.view());
  EXPECT_EQ(r.status, PlanStatus::kWaitingForPeople);
  EXPECT_TRUE(r.zero());
  EXPECT_EQ(r.best, -1);
  EXPECT_NE(r.reason.find("waiting for a person"), std::string::npos);
  EXPECT_NE(r.reason.find("footprint"), std::string::npos);
  // A person farther than yield_distance does not block the way: a plain failure again.
  planner.setPeople({ PredictedPerson{ social_layer::core::PersonState{ 3.5, 2.5, 0.0, 0.0 }, 0.0 } });
  EXPECT_EQ(planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.2, 0.0, m.view()).status,
            PlanStatus::kNoAdmissibleTrajectory);
  // yield_distance 0: never wait.
  PlannerParams never = params();
  never.yield_distance = 0.0;
  Planner strict = makePlanner(never);
  strict.setGoal(Pose2{ 4.0, 2.5, 0.0 });
  strict.setPeople({ PredictedPerson{ social_layer::core::PersonState{ 2.0, 2.5, 0.0, 0.0 }, 0.0 } });
  EXPECT_EQ(strict.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.2, 0.0, m.view()).status,
            PlanStatus::kNoAdmissibleTrajectory);
}

TEST(Planner, PersonWalkingIntoAStoppedRobotLeavesStoppingAdmissible)
{
  // Free grid, robot standing still, a person 1.2 m ahead walking at it at 1.1 m/s: every moving
  // candidate reaches the person's body within the horizon, but standing still stays admissible (the
  // planner never fails because somebody walks into it).
  Costmap m(100, 100, 0.05, 0.0, 0.0, costs::FREE_SPACE);
  Planner planner = makePlanner();
  planner.setGoal(Pose2{ 4.5, 2.5, 0.0 });
  planner.setPeople({ PredictedPerson{ social_layer::core::PersonState{ 2.2, 2.5, -1.1, 0.0 }, 0.0 } });
  const PlanResult r = planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.0, 0.0, m.view());
  ASSERT_GE(r.best, 0) << toString(r.status) << ": " << r.reason;
  std::size_t admissible_moving = 0;
  for (std::size_t i = 0; i < planner.candidateCount(); ++i)
    if (!planner.table().rejected(i) && std::fabs(planner.candidates()[i].v) > 1e-3)
      ++admissible_moving;
  std::size_t admissible_still = 0;
  for (std::size_t i = 0; i < planner.candidateCount(); ++i)
    if (!planner.table().rejected(i) && std::fabs(planner.candidates()[i].v) <= 1e-3)
      ++admissible_still;
  EXPECT_GT(admissible_still, 0u);
  EXPECT_LT(admissible_moving, planner.candidateCount() - admissible_still);
}

// crowd_hall_1003 (crowd tuning set): a walker crosses 0.4 m in front of a robot that stands still. Every
// forward way out leads across his path; standing keeps 0.4 m, inside the rejection distance. With
// evasion_reverse_speed the evasion backs away - unless something is behind the robot.
TEST(Planner, ReverseEvasionBacksAwayFromAWalkerCrossingJustAhead)
{
  const PredictedPerson walker{ social_layer::core::PersonState{ 1.4, 3.5, 0.0, -1.0 }, 0.0 };
  const Pose2 robot{ 1.0, 2.5, 0.0 };
  const auto plan = [&](double reverse_speed, bool wall_behind) {
    Costmap m(100, 100, 0.05, 0.0, 0.0, costs::FREE_SPACE);
    if (wall_behind)
    {
      // a wall 0.05 m behind the robot's back, inflated by the robot radius as a costmap does
      fillRect(m, 0.0, 0.0, 0.95, 5.0, costs::INSCRIBED_INFLATED_OBSTACLE);
      fillRect(m, 0.0, 0.0, 0.75, 5.0, costs::LETHAL_OBSTACLE);
    }
    PlannerParams p = params();
    p.evasion_reverse_speed = reverse_speed;
    p.evasion_time_step = 0.1;  // the standing rollout is one pose at 1.7 s, after the walker has passed
    Planner planner = makePlanner(p);
    planner.setGoal(Pose2{ 4.5, 2.5, 0.0 });
    planner.setPeople({ walker });
    return planner.computeVelocityCommands(robot, 0.0, 0.0, m.view());
  };
  const PlanResult forward_only = plan(0.0, false), reversing = plan(0.2, false), walled = plan(0.2, true);
  std::printf("status %s w %.2f; forward only: v %.2f (%s); reverse 0.2: v %.2f (%s); wall behind: v %.2f (%s)\n", toString(reversing.status), reversing.w, forward_only.v,
              forward_only.reason.c_str(), reversing.v, reversing.reason.c_str(), walled.v, walled.reason.c_str());
  EXPECT_GE(forward_only.v, 0.0);
  EXPECT_LT(reversing.v, 0.0);
  EXPECT_GE(reversing.v, -0.2);
  EXPECT_NE(reversing.reason.find("evading backwards"), std::string::npos) << reversing.reason;
  EXPECT_GE(walled.v, 0.0) << "reversed into the wall behind: " << walled.reason;
}

// An evasion is one INFO line when it begins and one when it ends (Planner::takeLogNotes), not one per cycle.
TEST(Planner, EvasionNoteSaysOnceWhenItBeginsAndWhenItEnds)
{
  const PredictedPerson walker{ social_layer::core::PersonState{ 1.4, 3.5, 0.0, -1.0 }, 0.0 };
  const Pose2 robot{ 1.0, 2.5, 0.0 };
  Costmap m(100, 100, 0.05, 0.0, 0.0, costs::FREE_SPACE);
  PlannerParams p = params();
  p.evasion_reverse_speed = 0.2;  // as above: the evasion backs away from the walker
  p.evasion_time_step = 0.1;
  Planner planner = makePlanner(p);
  planner.setGoal(Pose2{ 4.5, 2.5, 0.0 });
  planner.setPeople({ walker });
  const PlanResult first = planner.computeVelocityCommands(robot, 0.0, 0.0, m.view());
  ASSERT_NE(first.reason.find("evading"), std::string::npos) << first.reason;
  std::vector<std::string> notes = planner.takeLogNotes();
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], first.reason);
  planner.computeVelocityCommands(robot, 0.0, 0.0, m.view());
  EXPECT_TRUE(planner.takeLogNotes().empty()) << "still evading: no new line";
  planner.setPeople({});
  planner.computeVelocityCommands(robot, 0.0, 0.0, m.view());
  notes = planner.takeLogNotes();
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("evasion over"), std::string::npos) << notes[0];
  planner.computeVelocityCommands(robot, 0.0, 0.0, m.view());
  EXPECT_TRUE(planner.takeLogNotes().empty());
}

// An evasion that ends because the robot arrived (the goal branch returns before the evasion is judged)
// still gets its closing line, once.
TEST(Planner, EvasionNoteEndsWhenTheRobotReachesTheGoal)
{
  const PredictedPerson walker{ social_layer::core::PersonState{ 1.4, 3.5, 0.0, -1.0 }, 0.0 };
  Costmap m(100, 100, 0.05, 0.0, 0.0, costs::FREE_SPACE);
  PlannerParams p = params();
  p.evasion_reverse_speed = 0.2;
  p.evasion_time_step = 0.1;
  Planner planner = makePlanner(p);
  const Pose2 goal{ 4.5, 2.5, 0.0 };
  planner.setGoal(goal);
  planner.setPeople({ walker });
  const PlanResult first = planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.0, 0.0, m.view());
  ASSERT_NE(first.reason.find("evading"), std::string::npos) << first.reason;
  ASSERT_EQ(planner.takeLogNotes().size(), 1u);
  const PlanResult at_goal = planner.computeVelocityCommands(goal, 0.0, 0.0, m.view());
  EXPECT_EQ(at_goal.status, PlanStatus::kGoalReached);
  std::vector<std::string> notes = planner.takeLogNotes();
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "evasion over: the robot is at the goal");
  planner.computeVelocityCommands(goal, 0.0, 0.0, m.view());
  EXPECT_TRUE(planner.takeLogNotes().empty());
}

// evasion_release_margin: an evasion under way ends only when the normal command keeps the predicted people
// beyond the too-close distance + the margin; starting one is unchanged. The walker of the tests above makes
// the robot evade; in the second cycle he is shifted back by dx (-x: his line crosses behind the robot). The
// smallest dx at which the evasion of a planner without the margin is over still leaves a planner with the
// margin evading, and one that was not evading does not start there.
TEST(Planner, EvasionReleaseMarginHoldsAnEvasionUntilThePersonIsClearByTheMargin)
{
  const Pose2 robot{ 1.0, 2.5, 0.0 };
  Costmap m(100, 100, 0.05, 0.0, 0.0, costs::FREE_SPACE);
  const auto walkerAt = [](double dx) {
    return PredictedPerson{ social_layer::core::PersonState{ 1.4 - dx, 3.5, 0.0, -1.0 }, 0.0 };
  };
  const auto secondCycle = [&](double margin, double dx, bool evade_first) {
    PlannerParams p = params();
    p.evasion_reverse_speed = 0.2;
    p.evasion_time_step = 0.1;
    p.evasion_release_margin = margin;
    Planner planner = makePlanner(p);
    planner.setGoal(Pose2{ 4.5, 2.5, 0.0 });
    if (evade_first)
    {
      planner.setPeople({ walkerAt(0.0) });
      const PlanResult first = planner.computeVelocityCommands(robot, 0.0, 0.0, m.view());
      EXPECT_NE(first.reason.find("evading"), std::string::npos) << "premise: " << first.reason;
    }
    planner.setPeople({ walkerAt(dx) });
    return planner.computeVelocityCommands(robot, 0.0, 0.0, m.view()).reason.find("evading") != std::string::npos;
  };
  double released = -1.0;
  for (double dx = 0.05; dx <= 3.0 && released < 0.0; dx += 0.05)
    if (!secondCycle(0.0, dx, true))
      released = dx;
  ASSERT_GT(released, 0.0) << "without the margin the evasion never ended";
  std::printf("without the margin the evasion ends with the walker shifted by %.2f m\n", released);
  EXPECT_TRUE(secondCycle(0.4, released, true)) << "with 0.4 m of margin it goes on";
  EXPECT_FALSE(secondCycle(0.4, released, false)) << "the margin does not start an evasion";
  EXPECT_FALSE(secondCycle(0.4, released + 2.0, true)) << "it ends once he is clear by the margin";
}

TEST(Planner, FastTowardsAnObstacleBeyondTheHorizonIsNotAdmissible)
{
  // A short horizon: the wall is beyond the simulated arc but within the braking distance.
  PlannerParams p = params();
  p.rollout.sim_time = 0.2;
  p.limits.max_vel_x = 2.0;
  p.limits.decel_lim_x = 0.5;  // 2 m/s needs 4 m to stop
  p.vx_samples = 3;
  p.vth_samples = 1;
  Costmap m(200, 100, 0.05, 0.0, 0.0);
  fillRect(m, 3.0, 0.0, 3.2, 5.0, costs::LETHAL_OBSTACLE);
  Planner planner = makePlanner(p);
  planner.setGoal(Pose2{ 9.0, 2.5, 0.0 });
  const PlanResult r = planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 2.0, 0.0, m.view());
  ASSERT_EQ(planner.candidateCount(), 3u);
  // samples v in V_d = [1.9, 2.0]... every one needs more than 2 m of free arc
  bool saw_admissibility = false;
  for (std::size_t i = 0; i < 3; ++i)
    if (planner.table().rejected(i))
      saw_admissibility |= std::string(planner.table().rejection(i).critic) == "admissible_velocities";
  EXPECT_TRUE(saw_admissibility);
  EXPECT_EQ(r.status, PlanStatus::kNoAdmissibleTrajectory);
  EXPECT_NE(r.reason.find("admissible_velocities"), std::string::npos);
}

TEST(Planner, WithinXyToleranceRotatesInPlaceThenReportsGoalReached)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  Planner planner = makePlanner();
  planner.setGoal(Pose2{ 2.0, 2.0, M_PI / 2 });
  PlanResult r = planner.computeVelocityCommands(Pose2{ 2.05, 2.0, 0.0 }, 0.0, 0.0, m.view());
  EXPECT_EQ(r.status, PlanStatus::kRotatingToGoal);
  EXPECT_DOUBLE_EQ(r.v, 0.0);
  EXPECT_GT(r.w, 0.0);
  EXPECT_LE(r.w, 3.2 * 0.1 + 1e-9);  // V_d from rest
  // latched: drifting just outside the xy tolerance keeps rotating instead of driving back
  r = planner.computeVelocityCommands(Pose2{ 2.2, 2.0, 1.0 }, 0.0, 0.3, m.view());
  EXPECT_EQ(r.status, PlanStatus::kRotatingToGoal);
  r = planner.computeVelocityCommands(Pose2{ 2.2, 2.0, M_PI / 2 - 0.1 }, 0.0, 0.3, m.view());
  EXPECT_EQ(r.status, PlanStatus::kGoalReached);
  EXPECT_TRUE(r.zero());
  EXPECT_TRUE(planner.isGoalReached(Pose2{ 2.2, 2.0, M_PI / 2 - 0.1 }));
}

TEST(Planner, InvalidInputIsAResultNotACrash)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  Planner planner = makePlanner();
  PlanResult r = planner.computeVelocityCommands(Pose2{ 1, 1, 0 }, 0.0, 0.0, m.view());
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_EQ(r.reason, "no goal");
  planner.setGoal(Pose2{ 3, 3, 0 });
  r = planner.computeVelocityCommands(Pose2{ std::nan(""), 1, 0 }, 0.0, 0.0, m.view());
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_TRUE(r.zero());
  r = planner.computeVelocityCommands(Pose2{ 1, 1, 0 }, std::numeric_limits<double>::infinity(), 0.0, m.view());
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  social_layer::core::GridView empty;
  r = planner.computeVelocityCommands(Pose2{ 1, 1, 0 }, 0.0, 0.0, empty);
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
}

TEST(Planner, SetParamsRejectsBadValuesAndKeepsTheOldOnes)
{
  Planner planner = makePlanner();
  PlannerParams bad = params();
  bad.weights.social = -1.0;
  try
  {
    planner.setParams(bad);
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("social_weight"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(planner.params().weights.social, params().weights.social);
  PlannerParams good = params();
  good.weights.heading = 3.0;
  planner.setParams(good);
  EXPECT_DOUBLE_EQ(planner.scorer().critic(1).weight(), 3.0);
}

TEST(PlannerParams, ValidateNamesEveryBadKey)
{
  const auto expectNamed = [](PlannerParams p, const std::string& key) {
    try
    {
      p.validate();
      ADD_FAILURE() << key << " not refused";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  PlannerParams p;
  p.vx_samples = 0;
  expectNamed(p, "vx_samples");
  p = PlannerParams();
  p.goal.yaw_goal_tolerance = 4.0;
  expectNamed(p, "yaw_goal_tolerance");
  p = PlannerParams();
  p.rollout.sim_time = -1;
  expectNamed(p, "sim_time");
  p = PlannerParams();
  p.clearance_max = std::nan("");
  expectNamed(p, "clearance_max");
  p = PlannerParams();
  p.weights.smoothness = -1.0;
  expectNamed(p, "smoothness_weight");
  p = PlannerParams();
  p.weights.passing = std::nan("");
  expectNamed(p, "passing_weight");
  p = PlannerParams();
  p.passing_offset = 0.0;
  expectNamed(p, "passing_offset");
  p = PlannerParams();
  p.yield_distance = -0.5;
  expectNamed(p, "yield_distance");
  for (double bad : { -0.1, 2.5, std::nan("") })
  {
    p = PlannerParams();
    p.evasion_release_margin = bad;
    expectNamed(p, "evasion_release_margin");
  }
}

// The angular-jerk window: consecutive planned commands change their angular acceleration by at most
// jerk_lim_theta x period; when nothing inside the window is admissible the planner samples all of V.
TEST(Planner, AngularJerkLimitBoundsTheChangeOfTurnAcceleration)
{
  Costmap m(120, 120, 0.05, 0.0, 0.0);
  PlannerParams p = params();
  p.jerk_lim_theta = 3.0;
  // the jerk window alone: the command hysteresis (an alternative smoother, applied only in the cycles the
  // window does not constrain) would hold a turn rate across the start-up cycles this test steps through
  p.command_hysteresis = 0.0;
  Planner planner = makePlanner(p);
  planner.setGoal(Pose2{ 1.0, 5.0, 0.0 });  // behind-left: wants to turn hard
  Pose2 robot{ 3.0, 3.0, 0.0 };
  double v = 0.2, w = 0.0, w_prev = 0.0, alpha_prev = 0.0;
  int checked = 0;
  for (int k = 0; k < 15; ++k)
  {
    const PlanResult r = planner.computeVelocityCommands(robot, v, w, m.view());
    ASSERT_EQ(r.status, PlanStatus::kFollowing) << r.reason;
    const double alpha = (r.w - w_prev) / p.control_period;
    // (at the static limit max_vel_theta the window is clipped: the acceleration drops to zero there;
    // below 0.1 m/s the window is not applied)
    const bool limited = k >= 1 && std::fabs(r.w) < p.limits.max_vel_theta - 1e-9 && v >= 0.1;
    checked += limited;
    if (limited)
      EXPECT_LE(std::fabs(alpha - alpha_prev), p.jerk_lim_theta * p.control_period + 1e-9)
          << "cycle " << k << " w " << r.w << " dropped " << planner.jerkWindowDropped() << " " << r.reason;
    alpha_prev = k >= 1 ? alpha : 0.0;
    w_prev = r.w;
    v = r.v;
    w = r.w;
    robot.theta += w * p.control_period;
  }
  EXPECT_GT(w, 0.3);  // still turned towards the goal
  EXPECT_GE(checked, 3);
  EXPECT_FALSE(planner.jerkWindowDropped());
}

TEST(Planner, AngularJerkWindowIsDroppedWhenNothingInsideIsAdmissible)
{
  Costmap m(120, 120, 0.05, 0.0, 0.0);
  PlannerParams p = params();
  p.jerk_lim_theta = 0.5;
  p.limits.acc_lim_theta = 6.0;  // V_d reaches w = +-0.6 rad/s within the period: a turn is possible
  Planner planner = makePlanner(p);
  planner.setGoal(Pose2{ 5.5, 3.0, 0.0 });
  Pose2 robot{ 2.0, 3.0, 0.0 };
  PlanResult r = planner.computeVelocityCommands(robot, 0.5, 0.0, m.view());
  r = planner.computeVelocityCommands(robot, 0.5, r.w, m.view());
  ASSERT_EQ(r.status, PlanStatus::kFollowing);
  EXPECT_FALSE(planner.jerkWindowDropped());
  // Driving at 0.5 m/s, a wall appears ahead: going on (nearly) straight collides at every speed V_d
  // leaves, only a hard turn outside the narrow jerk window is free; the planner must find it rather
  // than report no trajectory.
  // (with the band of 253 cells an inflation layer paints around it: the round robot's centre must stay out)
  fillRect(m, 2.62, 0.0, 3.3, 3.8, costs::INSCRIBED_INFLATED_OBSTACLE);
  fillRect(m, 2.82, 0.0, 3.1, 3.6, costs::LETHAL_OBSTACLE);
  r = planner.computeVelocityCommands(robot, 0.5, r.w, m.view());
  EXPECT_EQ(r.status, PlanStatus::kFollowing) << r.reason;
  EXPECT_TRUE(planner.jerkWindowDropped());
  EXPECT_GT(std::fabs(r.w), 0.3);
}

// Command hysteresis: a goal a little to the left makes a slight left turn score best; with the hysteresis
// the straight command of the last cycle is kept (it scores within the margin), without it the turn wins;
// a goal far to the left beats any small margin.
TEST(Planner, CommandHysteresisKeepsTheLastTurnRateAgainstANearTie)
{
  Costmap m(100, 100, 0.05, 0.0, 0.0);
  const auto secondCommand = [&](double hysteresis, double goal_y) {
    PlannerParams p = params();
    p.command_hysteresis = hysteresis;
    Planner planner = makePlanner(p);
    planner.setGoal(Pose2{ 4.5, 2.5, 0.0 });
    const PlanResult first = planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.5, 0.0, m.view());
    EXPECT_EQ(first.w, 0.0);  // straight at a goal straight ahead
    planner.moveGoal(Pose2{ 4.5, goal_y, 0.0 });
    return planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.5, 0.0, m.view());
  };
  EXPECT_GT(secondCommand(0.0, 2.75).w, 0.0);  // the near-tie turn wins without hysteresis
  EXPECT_EQ(secondCommand(0.02, 2.75).w, 0.0);  // kept: the goal is 4 deg off
  EXPECT_GT(secondCommand(0.02, 3.5).w, 0.0);  // 16 deg off: a clear reason to turn still wins
  EXPECT_EQ(secondCommand(0.1, 3.5).w, 0.0);  // ... unless the margin is larger than that gain
  PlannerParams bad = params();
  bad.command_hysteresis = -0.1;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}
