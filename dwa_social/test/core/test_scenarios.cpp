// Closed-loop scenarios (ROS-free): the DWA with the global planner on the layered costmap, a unicycle
// integrated in the test, people moved by the test through a core::SocialLayer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "scenario_world.h"
#include "social_layer/core/cost_values.h"

using scenario::Box;
using scenario::Outcome;
using scenario::World;
using dwa_social::core::Pose2;
namespace sl = social_layer::core;

TEST(Scenario, ReachesAGoalAroundABoxWithoutTouchingIt)
{
  World world({ Box{ 2.5, 2.3, 3.5, 3.7 } }, false);
  const Outcome out = world.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0);
  ASSERT_TRUE(out.reached) << "ended at " << out.poses.back().x << ", " << out.poses.back().y;
  EXPECT_GT(out.min_box_distance, World::kRobotRadius);
  EXPECT_NEAR(out.poses.back().x, 5.3, 0.2);
  EXPECT_NEAR(out.poses.back().y, 3.0, 0.2);
}

TEST(Scenario, StandingPersonBesideTheLineIsPassedFartherWithTheSocialLayer)
{
  const auto person = [](double) { return std::vector<sl::PersonState>{ sl::PersonState{ 3.0, 3.55, 0.0, 0.0 } }; };
  World plain({}, false), social({}, true);
  const Outcome without = plain.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, person);
  const Outcome with = social.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, person);
  ASSERT_TRUE(without.reached);
  ASSERT_TRUE(with.reached);
  EXPECT_LT(without.min_person_distance, 0.6);  // the costmap without people drives straight by
  EXPECT_GT(with.min_person_distance, without.min_person_distance + 0.3);
}

namespace
{
// Robot x at which it crosses the walking person's line, and where the person was then.
struct Crossing
{
  bool crossed = false;
  double robot_y = 0.0;
  double person_y = 0.0;
};

Crossing crossing(const Outcome& out, double line_x)
{
  Crossing c;
  for (std::size_t k = 1; k < out.poses.size(); ++k)
    if (out.poses[k - 1].x < line_x && out.poses[k].x >= line_x)
    {
      c.crossed = true;
      c.robot_y = out.poses[k].y;
      c.person_y = out.people[k].at(0).y;
      return c;
    }
  return c;
}
}  // namespace

TEST(Scenario, PersonWalkingAcrossAnIntersectionIsPassedBehindNotInFront)
{
  // Two 1.6 m wide corridors cross at x = 3.5, y = 3. The person walks +y at 0.5 m/s along x = 3.5 and
  // reaches the robot's line (y = 3) at t = 7.2 s; a robot blind to people gets there first and cuts
  // in front.
  const std::vector<Box> walls = { Box{ 0.0, 0.0, 2.7, 2.2 }, Box{ 4.3, 0.0, 6.0, 2.2 }, Box{ 0.0, 3.8, 2.7, 6.0 },
                                   Box{ 4.3, 3.8, 6.0, 6.0 } };
  const auto walker = [](double t) {
    return std::vector<sl::PersonState>{ sl::PersonState{ 3.5, -0.6 + 0.5 * t, 0.0, 0.5 } };
  };
  World plain(walls, false), social(walls, true);
  const Outcome blind = plain.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, walker);
  const Outcome aware = social.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, walker);
  const Crossing cb = crossing(blind, 3.5), ca = crossing(aware, 3.5);
  ASSERT_TRUE(cb.crossed);
  EXPECT_LT(cb.person_y, cb.robot_y) << "the blind baseline should cross in front (scenario sanity)";
  ASSERT_TRUE(aware.reached);
  ASSERT_TRUE(ca.crossed);
  EXPECT_GT(ca.person_y, ca.robot_y) << "crossed in front of the person: robot y " << ca.robot_y << ", person y "
                                     << ca.person_y;
  EXPECT_GT(aware.min_person_distance, 0.25 + World::kRobotRadius);
  EXPECT_GT(aware.min_box_distance, World::kRobotRadius);
}

namespace
{
// Open space (a 10 m x 10 m hall, no walls): the robot drives along y = 5 from x = 1 to x = 9; a person
// walks +y along x = 5 at `speed`, timed to be on the robot's line when the robot gets there.
constexpr double kLineX = 5.0, kRobotY = 5.0;
std::function<std::vector<sl::PersonState>(double)> openSpaceWalker(double speed, double meet_time)
{
  return [speed, meet_time](double t) {
    return std::vector<sl::PersonState>{ sl::PersonState{ kLineX, kRobotY + speed * (t - meet_time), 0.0, speed } };
  };
}

Outcome runOpenSpaceCrossing(double speed, double meet_time, double predicted_weight)
{
  World hall({}, true, 10.0);
  hall.predictPeople(true);
  dwa_social::core::PlannerParams p = World::plannerParams();
  p.weights.predicted_social = predicted_weight;
  if (predicted_weight == 0.0)  // the old planner: no smoothness and passing critics, the grid path
  {
    p.weights.smoothness = p.weights.passing = 0.0;
    dwa_social::core::GlobalPlannerParams grid_path;
    grid_path.shortcut_path = false;
    hall.setGlobalPlannerParams(grid_path);
  }
  return hall.run(Pose2{ 1.0, kRobotY, 0.0 }, Pose2{ 9.0, kRobotY, 0.0 }, 60.0, openSpaceWalker(speed, meet_time), p);
}

// Body radius of the social layer's default model + the robot radius + 0.3 m.
constexpr double kClearanceNeeded = 0.25 + World::kRobotRadius + 0.3;
}  // namespace

// The weight-0 runs are the old behaviour (snapshot costmap only) and show the scenario can fail.
TEST(Scenario, PersonCrossingInOpenSpaceIsPassedBehindWithThePrediction)
{
  for (const double speed : { 1.0, 1.3 })
  {
    const double meet = 8.5;  // s, when the robot would reach x = 5 without people
    const Outcome blind = runOpenSpaceCrossing(speed, meet, 0.0);
    const Outcome aware = runOpenSpaceCrossing(speed, meet, World::plannerParams().weights.predicted_social);
    const Crossing cb = crossing(blind, kLineX), ca = crossing(aware, kLineX);
    ASSERT_TRUE(cb.crossed) << speed;
    EXPECT_LT(cb.person_y, cb.robot_y) << "speed " << speed << ": without the prediction the robot should cross in "
                                       << "front (old behaviour, scenario sanity)";
    ASSERT_TRUE(aware.reached) << "speed " << speed << ", ended at " << aware.poses.back().x << ", "
                               << aware.poses.back().y;
    ASSERT_TRUE(ca.crossed);
    EXPECT_GT(ca.person_y, ca.robot_y) << "speed " << speed << ": crossed in front of the person: robot y "
                                       << ca.robot_y << ", person y " << ca.person_y;
    EXPECT_GT(aware.min_person_distance, kClearanceNeeded) << "speed " << speed;
    std::printf("speed %.1f: blind crossing robot y %.2f person y %.2f min %.2f | predicted robot y %.2f person y "
                "%.2f min %.2f time %.1f s (blind %.1f s)\n",
                speed, cb.robot_y, cb.person_y, blind.min_person_distance, ca.robot_y, ca.person_y,
                aware.min_person_distance, aware.time, blind.time);
  }
}

namespace
{
// A 3 m wide corridor (y in [4.5, 7.5]) along x in a 12 m x 12 m map; the robot drives from x = 1 to
// x = 11 along its centre line y = 6; a person walks the other way at `speed` along y = 6.1, straight
// on (it does not give way: the robot has to).
constexpr double kCorridorY = 6.0;
const std::vector<Box> kCorridorWalls = { Box{ 0.0, 0.0, 12.0, 4.5 }, Box{ 0.0, 7.5, 12.0, 12.0 } };

std::function<std::vector<sl::PersonState>(double)> oncomingWalker(double speed)
{
  return [speed](double t) {
    return std::vector<sl::PersonState>{ sl::PersonState{ 11.5 - speed * t, kCorridorY + 0.1, -speed, 0.0 } };
  };
}

Outcome runHeadOn(double speed, const dwa_social::core::PlannerParams& p)
{
  World corridor(kCorridorWalls, true, 12.0);
  corridor.predictPeople(true);
  return corridor.run(Pose2{ 1.0, kCorridorY, 0.0 }, Pose2{ 11.0, kCorridorY, 0.0 }, 60.0, oncomingWalker(speed), p);
}

// Robot y when the person passes it (the person's x crosses the robot's x).
double passingY(const Outcome& out, double& person_y)
{
  for (std::size_t k = 0; k < out.poses.size(); ++k)
    if (!out.people[k].empty() && out.people[k][0].x <= out.poses[k].x)
    {
      person_y = out.people[k][0].y;
      return out.poses[k].y;
    }
  person_y = std::nan("");
  return std::nan("");
}
}  // namespace

TEST(Scenario, OncomingPersonInACorridorIsPassedOnTheRightAndTheGoalReached)
{
  for (const double speed : { 0.8, 1.1 })
  {
    const Outcome out = runHeadOn(speed, World::plannerParams());
    double person_y = 0.0;
    const double robot_y = passingY(out, person_y);
    ASSERT_TRUE(out.reached) << "speed " << speed << ", ended at " << out.poses.back().x << ", "
                             << out.poses.back().y;
    EXPECT_LT(robot_y, person_y - 0.6) << "speed " << speed << ": not kept to the right";
    EXPECT_GT(out.min_person_distance, kClearanceNeeded) << "speed " << speed;
    EXPECT_GT(out.min_box_distance, World::kRobotRadius);
    std::printf("speed %.1f: passed at robot y %.2f (person y %.2f), min distance %.2f m, goal after %.1f s\n", speed,
                robot_y, person_y, out.min_person_distance, out.time);
  }
}

namespace
{
// Sign changes of the turn rate (from consecutive poses: the commanded w of each 0.1 s step), ignoring
// |w| < 0.05 rad/s as social_eval's omega_deadband does.
int omegaSignFlips(const Outcome& out)
{
  int flips = 0, last = 0;
  for (std::size_t k = 1; k < out.poses.size(); ++k)
  {
    const double w = std::remainder(out.poses[k].theta - out.poses[k - 1].theta, 2.0 * M_PI) / 0.1;
    const int s = w > 0.05 ? 1 : (w < -0.05 ? -1 : 0);
    if (s != 0 && last != 0 && s != last)
      ++flips;
    if (s != 0)
      last = s;
  }
  return flips;
}
}  // namespace

TEST(Scenario, SmoothnessCriticReducesTurnRateSignFlipsPastAStandingPerson)
{
  // A standing person seen through a tracker: position and velocity jitter (deterministic, ~0.1 m,
  // ~0.15 m/s) as the fused tracks have, which makes the social terms' minimum move every cycle.
  const auto person = [](double t) {
    return std::vector<sl::PersonState>{ sl::PersonState{ 3.0 + 0.08 * std::sin(7.3 * t), 3.3 + 0.08 * std::cos(5.1 * t),
                                                          0.15 * std::sin(3.7 * t), 0.15 * std::cos(4.3 * t) } };
  };
  dwa_social::core::PlannerParams rough = World::plannerParams();
  rough.weights.smoothness = 0.0;
  World a({}, true), b({}, true);
  a.predictPeople(true);
  b.predictPeople(true);
  const Outcome without = a.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, person, rough);
  const Outcome with = b.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, person);
  ASSERT_TRUE(without.reached);
  ASSERT_TRUE(with.reached);
  std::printf("w sign flips: smoothness off %d, on %d; min distance %.2f / %.2f m\n", omegaSignFlips(without),
              omegaSignFlips(with), without.min_person_distance, with.min_person_distance);
  EXPECT_LT(omegaSignFlips(with), omegaSignFlips(without));
  EXPECT_GT(with.min_person_distance, without.min_person_distance - 0.1);
}

namespace
{
// A 0.2 m thick wall across the 6 m map at x in [2.9, 3.1] with a door of `width` m (a multiple of the
// 0.05 m cells, the opening's edges on cell boundaries) from y = 2.6. Costmaps as in the navigator
// (config/navigator.yaml): robot_radius 0.2 m (= inscribed radius of the inflation), inflation 0.55 m
// globally and 0.35 m locally, cost_scaling_factor 10.
std::vector<Box> wallWithDoor(double width)
{
  return { Box{ 2.9, 0.0, 3.1, 2.6 }, Box{ 2.9, 2.6 + width, 3.1, 6.0 } };
}
constexpr double kLocalInflation = 0.35;
const Pose2 kDoorStart{ 1.0, 2.0, 0.0 };
const Pose2 kDoorGoal{ 5.0, 4.0, 0.0 };
}  // namespace

// costmap_2d's convention: the inflation already holds the robot's radius, so the round robot's centre
// only has to stay off 253/254 cells (more than the 0.2 m inscribed radius from a wall), not 2 r away.
// Under the old convention (no 253 anywhere under the footprint) a 0.4 m wide robot could not pass a
// door narrower than about 0.9 m.
TEST(Scenario, RoundRobotPassesAnEightyFiveCentimetreDoorAndReachesTheGoal)
{
  World world(wallWithDoor(0.85), false, 6.0, kLocalInflation);
  dwa_social::core::GlobalPlanner global(dwa_social::core::GlobalPlannerParams{});
  const auto plan = global.makePlan(world.globalGrid(kDoorStart), kDoorStart.x, kDoorStart.y, kDoorGoal.x, kDoorGoal.y);
  ASSERT_TRUE(plan.ok) << plan.reason;
  const Outcome out = world.run(kDoorStart, kDoorGoal, 60.0);
  ASSERT_TRUE(out.reached) << "ended at " << out.poses.back().x << ", " << out.poses.back().y;
  EXPECT_NEAR(out.poses.back().x, kDoorGoal.x, 0.2);
  EXPECT_NEAR(out.poses.back().y, kDoorGoal.y, 0.2);
  EXPECT_GT(out.min_box_distance, World::kRobotRadius) << "the body touched the wall";
  // it went through the opening (y in [2.6, 3.45]) when crossing the wall
  bool crossed = false;
  for (std::size_t k = 1; k < out.poses.size(); ++k)
    if (out.poses[k - 1].x < 3.0 && out.poses[k].x >= 3.0)
    {
      crossed = true;
      EXPECT_GT(out.poses[k].y, 2.6 + World::kRobotRadius);
      EXPECT_LT(out.poses[k].y, 3.45 - World::kRobotRadius);
    }
  EXPECT_TRUE(crossed);
  std::printf("0.85 m door: goal after %.1f s, min distance to the wall %.3f m\n", out.time, out.min_box_distance);
}

TEST(Scenario, RoundRobotDoesNotPassAThirtyFiveCentimetreDoor)
{
  World world(wallWithDoor(0.35), false, 6.0, kLocalInflation);
  dwa_social::core::GlobalPlanner global(dwa_social::core::GlobalPlannerParams{});
  const auto plan = global.makePlan(world.globalGrid(kDoorStart), kDoorStart.x, kDoorStart.y, kDoorGoal.x, kDoorGoal.y);
  EXPECT_FALSE(plan.ok) << "planned through a door narrower than the robot";
  // the local costmap closes the door too: every cell of the opening is 253 or 254
  const auto local = world.localGrid(kDoorStart);
  for (double y = 2.625; y < 2.95; y += 0.05)
  {
    unsigned i, j;
    ASSERT_TRUE(local.worldToMap(3.0, y, i, j));
    EXPECT_GE(local.data[local.index(i, j)], social_layer::costs::INSCRIBED_INFLATED_OBSTACLE) << y;
  }
  const Outcome out = world.run(kDoorStart, kDoorGoal, 30.0);
  EXPECT_FALSE(out.reached);
  for (const Pose2& p : out.poses)
    ASSERT_LT(p.x, 2.9) << "the robot entered the door at y " << p.y;
  EXPECT_GT(out.min_box_distance, World::kRobotRadius) << "the body touched the wall";
}

namespace
{
// RMS of the second difference of the turn rate (rad/s^3), from the poses as omegaSignFlips reads them.
double angularJerkRms(const Outcome& out)
{
  std::vector<double> w;
  for (std::size_t k = 1; k < out.poses.size(); ++k)
    w.push_back(std::remainder(out.poses[k].theta - out.poses[k - 1].theta, 2.0 * M_PI) / 0.1);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 2; k < w.size(); ++k, ++n)
  {
    const double j = (w[k] - 2.0 * w[k - 1] + w[k - 2]) / (0.1 * 0.1);
    sum += j * j;
  }
  return n ? std::sqrt(sum / n) : 0.0;
}
}  // namespace

// A straight run with nothing in the way (robot facing the goal 8 m ahead, no people): the commanded turn
// rate stays exactly 0. With the plain even grid of 20 turn-rate samples around w = 0 there is no 0 to
// pick, and the command alternated +-0.01 rad/s every cycle (angular jerk RMS 3.0 rad/s^3 here, 4.2
// rad/s^3 in social_sim); velocity_samples.h anchors 0 and the held command in the grid.
TEST(Scenario, AStraightRunCommandsNoTurnAtAll)
{
  World hall({}, false, 10.0);
  const Outcome out = hall.run(Pose2{ 1.0, 5.0, 0.0 }, Pose2{ 9.0, 5.0, 0.0 }, 40.0,
                               [](double) { return std::vector<sl::PersonState>{}; }, World::plannerParams());
  ASSERT_TRUE(out.reached);
  double max_turn = 0.0;
  for (std::size_t k = 1; k < out.poses.size(); ++k)
    max_turn = std::max(max_turn, std::fabs(std::remainder(out.poses[k].theta - out.poses[k - 1].theta, 2.0 * M_PI)));
  std::printf("straight run: angular jerk RMS %.3f rad/s^3, largest turn per cycle %.4f rad\n", angularJerkRms(out),
              max_turn);
  EXPECT_LT(angularJerkRms(out), 0.2);
  EXPECT_EQ(omegaSignFlips(out), 0);
}

// The angular jerk window: past the jittering tracked person of the smoothness test, the command's
// angular jerk drops (to about half), without losing the goal or distance. It does not reduce the
// turn-rate sign flips (the smoothness critic does that); they may rise by a couple. Measured on the
// grid path (shortcut_path false), where it was introduced: on the shortcut path (the default) the
// window no longer helps here (jerk 14.3 -> 13.6 rad/s^3, min distance 1.14 -> 0.76 m), one reason it
// stays off by default.
TEST(Scenario, AngularJerkLimitSmoothsTheCommandPastAJitteringPerson)
{
  const auto person = [](double t) {
    return std::vector<sl::PersonState>{ sl::PersonState{ 3.0 + 0.08 * std::sin(7.3 * t), 3.3 + 0.08 * std::cos(5.1 * t),
                                                          0.15 * std::sin(3.7 * t), 0.15 * std::cos(4.3 * t) } };
  };
  dwa_social::core::PlannerParams free = World::plannerParams(), limited = World::plannerParams();
  free.jerk_lim_theta = 0.0;
  limited.jerk_lim_theta = 3.0;
  World a({}, true), b({}, true);
  a.predictPeople(true);
  b.predictPeople(true);
  dwa_social::core::GlobalPlannerParams grid_path;
  grid_path.shortcut_path = false;
  a.setGlobalPlannerParams(grid_path);
  b.setGlobalPlannerParams(grid_path);
  const Outcome without = a.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, person, free);
  const Outcome with = b.run(Pose2{ 0.7, 3.0, 0.0 }, Pose2{ 5.3, 3.0, 0.0 }, 40.0, person, limited);
  ASSERT_TRUE(without.reached);
  ASSERT_TRUE(with.reached);
  std::printf("angular jerk RMS: limit off %.1f, on %.1f rad/s^3; flips %d / %d; min distance %.2f / %.2f m\n",
              angularJerkRms(without), angularJerkRms(with), omegaSignFlips(without), omegaSignFlips(with),
              without.min_person_distance, with.min_person_distance);
  EXPECT_LT(angularJerkRms(with), 0.6 * angularJerkRms(without));
  EXPECT_LE(omegaSignFlips(with), omegaSignFlips(without) + 2);
  EXPECT_GT(with.min_person_distance, without.min_person_distance - 0.1);
}

// A 3.48 m corridor with five people standing on a circle against the left wall, leaving a 1.40 m gap
// by the right wall (dev suite world standing_group_1002, simulator people as they stood). Without the
// stall relaxation the robot stops at the edge of the group's personal spaces (every forward
// trajectory costs more than the velocity term pays) and never arrives; with it (the default) it
// passes through the gap, never touching a body.
TEST(Scenario, StallRelaxationLetsTheRobotThroughTheGapBesideAStandingGroup)
{
  const std::vector<Box> walls = { Box{ 0.0, 0.0, 14.0, 1.26 }, Box{ 0.0, 4.74, 14.0, 6.0 } };  // free y in [1.26, 4.74]
  const auto group = [](double) {
    std::vector<sl::PersonState> g;
    for (const auto& p : { std::pair<double, double>{ 7.7, 4.3 }, { 6.852, 4.129 }, { 6.753, 3.27 }, { 7.539, 2.91 },
                           { 8.124, 3.547 } })
      g.push_back(sl::PersonState{ p.first, p.second, 0.0, 0.0 });
    return g;
  };
  dwa_social::core::PlannerParams off = World::plannerParams(), on = World::plannerParams();
  off.stall.stall_time = 0.0;
  off.stall.progress_time = 0.0;  // its moving form would relax here too (standing still is no progress)
  World a(walls, true, 14.0), b(walls, true, 14.0);
  a.predictPeople(true);
  b.predictPeople(true);
  const Outcome frozen = a.run(Pose2{ 1.5, 3.0, 0.0 }, Pose2{ 11.6, 3.0, 0.0 }, 60.0, group, off);
  const Outcome passed = b.run(Pose2{ 1.5, 3.0, 0.0 }, Pose2{ 11.6, 3.0, 0.0 }, 60.0, group, on);
  std::printf("stall relaxation off: reached %d, ended at x %.2f; on: reached %d in %.1f s, min person distance %.2f m\n",
              frozen.reached, frozen.poses.back().x, passed.reached, passed.time, passed.min_person_distance);
  EXPECT_FALSE(frozen.reached) << "scenario sanity: the robot should freeze without the relaxation";
  ASSERT_TRUE(passed.reached) << "ended at " << passed.poses.back().x << ", " << passed.poses.back().y;
  EXPECT_GT(passed.min_person_distance, 0.25 + World::kRobotRadius);
  EXPECT_GT(passed.min_box_distance, World::kRobotRadius);
}

// An inattentive walker catches up from behind along the robot's line in a 2.9 m corridor (dev suite
// world overtaken_1001: 1.56 m/s, starting 2.1 m behind once the robot is under way) and does not
// yield. Without evasion the predicted_social critic refuses every forward trajectory, the robot stops
// in the walker's line and is walked into; with it (the default) the robot moves out of the line.
TEST(Scenario, EvasionGetsTheRobotOutOfTheWayOfAnInattentiveOvertaker)
{
  const std::vector<Box> walls = { Box{ 0.0, 0.0, 16.0, 1.55 }, Box{ 0.0, 4.45, 16.0, 6.0 } };  // y in [1.55, 4.45]
  // starts walking at t = 4 s from x = 0.5 (the robot is then near x = 2.3), on the robot's line
  const auto walker = [](double t) {
    const double x = t < 4.0 ? 0.5 : 0.5 + 1.56 * (t - 4.0);
    return std::vector<sl::PersonState>{ sl::PersonState{ x, 2.95, t < 4.0 ? 0.0 : 1.56, 0.0 } };
  };
  dwa_social::core::PlannerParams off = World::plannerParams(), on = World::plannerParams();
  off.evade_people = false;
  World a(walls, true, 16.0), b(walls, true, 16.0);
  a.predictPeople(true);
  b.predictPeople(true);
  const Outcome stopped = a.run(Pose2{ 1.5, 3.0, 0.0 }, Pose2{ 14.0, 3.0, 0.0 }, 60.0, walker, off);
  const Outcome evaded = b.run(Pose2{ 1.5, 3.0, 0.0 }, Pose2{ 14.0, 3.0, 0.0 }, 60.0, walker, on);
  const double contact = 0.25 + World::kRobotRadius;
  std::printf("overtaker: evasion off min distance %.2f m, on %.2f m (contact below %.2f), reached %d / %d\n",
              stopped.min_person_distance, evaded.min_person_distance, contact, stopped.reached, evaded.reached);
  EXPECT_LT(stopped.min_person_distance, contact) << "scenario sanity: without evasion the walker runs into the robot";
  EXPECT_GT(evaded.min_person_distance, contact);
  EXPECT_GT(evaded.min_box_distance, World::kRobotRadius);
  EXPECT_TRUE(evaded.reached);
}

// The default since session 8 (session 7's opt-in). A walker approaches the robot's line from the side and crosses it
// 2 m behind the robot (open 10 m hall, robot along y = 5 from x = 1 to 9 at up to 0.5 m/s; the walker
// walks -y along x = 5 at 1.2 m/s, on the line at t = 12 s, when the robot is near x = 7). The paper's egg (sigma_h = 2 v = 2.4 m) drawn
// where the walker is reaches 6 m ahead of him and covers the line in front of the robot long before he
// gets there; scored again around every predicted position it reaches as far beyond. With walkers left
// to the prediction (the navigator's costmaps draw standing people only) and the prediction's own 1 s
// egg, the robot keeps going and passes ahead of him as the prediction says it can, keeping its
// distance; with the walker's egg in the costmap and the 2 s egg in the prediction it gives way to a
// person who was never in its way (21.1 s against 18.2 s; here either change alone is enough: 18.6 s
// with the egg drawn and the 1 s prediction, 18.2 s with walkers undrawn and the 2 s prediction).
TEST(Scenario, AWalkerWhoWillCrossBehindTheRobotDoesNotMakeItGiveWay)
{
  const auto walker = [](double t) {
    return std::vector<sl::PersonState>{ sl::PersonState{ 5.0, 5.0 + 1.2 * (12.0 - t), 0.0, -1.2 } };
  };
  dwa_social::core::PlannerParams paper = World::plannerParams(), shipped = World::plannerParams();
  paper.prediction.velocity_scale = 0.0;  // the social layer's own 2 s (the default)
  World drawn({}, true, 10.0), predicted({}, true, 10.0);
  drawn.predictPeople(true);
  predicted.predictPeople(true);
  predicted.drawMovingPeople(false);
  const Outcome a = drawn.run(Pose2{ 1.0, 5.0, 0.0 }, Pose2{ 9.0, 5.0, 0.0 }, 60.0, walker, paper);
  const Outcome b = predicted.run(Pose2{ 1.0, 5.0, 0.0 }, Pose2{ 9.0, 5.0, 0.0 }, 60.0, walker, shipped);
  World empty({}, true, 10.0);
  const Outcome free = empty.run(Pose2{ 1.0, 5.0, 0.0 }, Pose2{ 9.0, 5.0, 0.0 }, 60.0, nullptr, shipped);
  const double path_a = a.pathLength(), path_b = b.pathLength();
  std::printf("walker crossing behind: drawn + 2 s egg %.1f s, %.1f m, min %.2f m | predicted only, 1 s egg %.1f s, "
              "%.1f m, min %.2f m | nobody %.1f s\n",
              a.time, path_a, a.min_person_distance, b.time, path_b, b.min_person_distance, free.time);
  ASSERT_TRUE(free.reached);
  ASSERT_TRUE(b.reached);
  EXPECT_GT(b.min_person_distance, kClearanceNeeded);
  EXPECT_LT(b.time, free.time + 1.0) << "the walker should cost the robot (almost) no time";
  EXPECT_LT(path_b, 8.3);
  EXPECT_LT(b.time + 2.0, a.time) << "scenario sanity: the walker's drawn egg should make the robot give way";
}

namespace
{
// rad: the largest angle between the robot's heading and the route's direction (+x) while it drove
// (>= 0.03 m per 0.1 s step), over the run; a loop reaches pi.
double largestTurnAwayWhileDriving(const Outcome& out)
{
  double worst = 0.0;
  for (std::size_t k = 1; k < out.poses.size(); ++k)
  {
    const double step = std::hypot(out.poses[k].x - out.poses[k - 1].x, out.poses[k].y - out.poses[k - 1].y);
    if (step >= 0.03)
      worst = std::max(worst, std::fabs(std::remainder(out.poses[k].theta, 2.0 * M_PI)));
  }
  return worst;
}

// A corridor `width` m wide along y = 6 with an inattentive walker coming down it at `speed`, `walker_dy` m
// to the robot's left; the navigator's limits and weights (the struct's defaults are navigator.yaml's,
// test_config_defaults), its local inflation and its costmaps' standing-people-only drawing.
Outcome runCorridorWalker(double width, double speed, double walker_dy, double max_angle)
{
  const double y0 = 6.0;
  World corridor({ Box{ 0.0, 0.0, 18.0, y0 - 0.5 * width }, Box{ 0.0, y0 + 0.5 * width, 18.0, 12.0 } }, true, 18.0,
                 0.35);
  corridor.predictPeople(true);
  corridor.drawMovingPeople(false);
  const auto walker = [=](double t) {
    return std::vector<sl::PersonState>{ sl::PersonState{ 16.5 - speed * t, y0 + walker_dy, -speed, 0.0 } };
  };
  dwa_social::core::PlannerParams p;
  p.heading_max_angle = max_angle;
  return corridor.run(Pose2{ 1.0, y0, 0.0 }, Pose2{ 16.0, y0, 0.0 }, 60.0, walker, p);
}
}  // namespace

// Session 14. In a 2.54 m corridor (generated head_on world 37005's width) a walker coming at the robot makes
// today's objective turn toward a wall and drive a full circle through his personal space in half the
// runs: the velocity term pays for speed in any direction. heading/max_angle (2 rad) refuses forward
// trajectories that turn farther from the route than that (and than the robot already faces): no run loops,
// and each reaches the goal sooner.
TEST(Scenario, HeadingMaxAngleStopsTheLoopsPastAWalkerInANarrowCorridor)
{
  int loops_before = 0;
  double time_before = 0.0, time_after = 0.0;
  for (const double speed : { 0.8, 1.0, 1.3 })
    for (const double dy : { 0.0, 0.3 })
    {
      const Outcome before = runCorridorWalker(2.54, speed, dy, 0.0);
      const Outcome after = runCorridorWalker(2.54, speed, dy, 2.0);
      const double turn_before = largestTurnAwayWhileDriving(before), turn_after = largestTurnAwayWhileDriving(after);
      std::printf("walker %.1f m/s, %+.1f m: max_angle off %s %.1f s, turned %.2f rad, min %.2f m | 2.0 %s %.1f s, "
                  "turned %.2f rad, min %.2f m\n",
                  speed, dy, before.reached ? "reached" : "NOT reached", before.time, turn_before,
                  before.min_person_distance, after.reached ? "reached" : "NOT reached", after.time, turn_after,
                  after.min_person_distance);
      loops_before += turn_before > 2.5;
      time_before += before.time;
      time_after += after.time;
      EXPECT_TRUE(after.reached) << "walker " << speed << " m/s, " << dy << " m";
      EXPECT_LT(turn_after, 2.3) << "walker " << speed << " m/s, " << dy << " m: looped";
      EXPECT_GT(after.min_box_distance, World::kRobotRadius);
    }
  EXPECT_GE(loops_before, 3) << "scenario sanity: without the guard the robot should loop in half the runs";
  EXPECT_LT(time_after, time_before);
}

// The same rule must not stop a swerve out of the way of a fast walker on the robot's line (generated
// head_on world 37002: 3 m corridor, an inattentive walker at 1.56 m/s): a full-rate swerve's 1.7 s rollout
// ends beyond 2 rad, but the evasion (evasion.h) may take it, so the robot gets out of his way as it does
// without the guard.
TEST(Scenario, HeadingMaxAngleLeavesTheEvasionItsSwerve)
{
  for (const double max_angle : { 0.0, 2.0 })
  {
    const Outcome out = runCorridorWalker(3.0, 1.56, 0.04, max_angle);
    std::printf("max_angle %.1f: %s after %.1f s, min person distance %.2f m, turned %.2f rad\n", max_angle,
                out.reached ? "reached" : "NOT reached", out.time, out.min_person_distance,
                largestTurnAwayWhileDriving(out));
    EXPECT_TRUE(out.reached) << "max_angle " << max_angle;
    EXPECT_GT(out.min_person_distance, 0.25 + World::kRobotRadius) << "max_angle " << max_angle << ": walked into";
  }
}
