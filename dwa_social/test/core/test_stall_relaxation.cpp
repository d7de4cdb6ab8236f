// Stall relaxation (core::StallRelaxation), ROS-free: every transition.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "dwa_social/core/stall_relaxation.h"

using namespace dwa_social::core;

namespace
{
// Run `seconds` of 10 Hz cycles with the same inputs; returns the last scale.
double runFor(StallRelaxation& s, double seconds, bool following, double v, const Pose2& at)
{
  double scale = s.scale();
  for (int k = 0; k < static_cast<int>(seconds * 10.0 + 0.5); ++k)
    scale = s.update(0.1, following, v, at);
  return scale;
}
}  // namespace

TEST(StallRelaxation, RelaxesStepByStepWhileStalledDownToTheFloor)
{
  StallRelaxation s;  // 5 s, x0.5, floor 0.125
  const Pose2 here{ 1.0, 2.0, 0.0 };
  EXPECT_DOUBLE_EQ(runFor(s, 4.9, true, 0.0, here), 1.0);
  EXPECT_DOUBLE_EQ(runFor(s, 0.1, true, 0.0, here), 0.5);
  EXPECT_DOUBLE_EQ(runFor(s, 5.0, true, 0.01, here), 0.25);  // creeping below stall_speed counts
  EXPECT_DOUBLE_EQ(runFor(s, 5.0, true, 0.0, here), 0.125);
  EXPECT_DOUBLE_EQ(runFor(s, 20.0, true, 0.0, here), 0.125);  // never below the floor
  EXPECT_TRUE(s.relaxed());
}

TEST(StallRelaxation, MovingRestartsTheTimerAndTravelRestoresTheWeights)
{
  StallRelaxation s;
  const Pose2 here{ 0.0, 0.0, 0.0 };
  runFor(s, 4.0, true, 0.0, here);
  runFor(s, 0.1, true, 0.3, here);  // a moment of motion: the stall starts over
  EXPECT_DOUBLE_EQ(runFor(s, 4.5, true, 0.0, here), 1.0);
  EXPECT_DOUBLE_EQ(runFor(s, 0.5, true, 0.0, here), 0.5);
  // moving on but still within resume_distance: stays relaxed
  EXPECT_DOUBLE_EQ(s.update(0.1, true, 0.3, Pose2{ 0.4, 0.0, 0.0 }), 0.5);
  // 0.5 m from where it began: restored
  EXPECT_DOUBLE_EQ(s.update(0.1, true, 0.3, Pose2{ 0.5, 0.0, 0.0 }), 1.0);
}

TEST(StallRelaxation, WaitingForPeopleRotatingOrForbiddenIsNoStall)
{
  StallRelaxation s;
  const Pose2 here{ 0.0, 0.0, 0.0 };
  EXPECT_DOUBLE_EQ(runFor(s, 30.0, false, 0.0, here), 1.0);  // kWaitingForPeople & co: not following
  runFor(s, 5.0, true, 0.0, here);
  EXPECT_TRUE(s.relaxed());
  s.allow(false);  // e.g. a person on the goal: restored at once, and no relaxing while forbidden
  EXPECT_FALSE(s.relaxed());
  EXPECT_DOUBLE_EQ(runFor(s, 30.0, true, 0.0, here), 1.0);
  s.allow(true);
  EXPECT_DOUBLE_EQ(runFor(s, 5.0, true, 0.0, here), 0.5);
  s.reset();  // a new goal
  EXPECT_DOUBLE_EQ(s.scale(), 1.0);
}

TEST(StallRelaxation, ZeroStallTimeIsOff)
{
  StallRelaxationParams p;
  p.stall_time = 0.0;
  StallRelaxation s(p);
  EXPECT_DOUBLE_EQ(runFor(s, 60.0, true, 0.0, Pose2{}), 1.0);
}

TEST(StallRelaxation, ValidationNamesTheParameter)
{
  auto expectNamed = [](StallRelaxationParams p, const std::string& name) {
    try
    {
      p.validate();
      FAIL() << name << " accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  StallRelaxationParams p;
  p.stall_time = -1.0;
  expectNamed(p, "stall_time");
  p = StallRelaxationParams{};
  p.relax_factor = 1.0;
  expectNamed(p, "stall_relax_factor");
  p = StallRelaxationParams{};
  p.min_scale = 0.0;
  expectNamed(p, "stall_min_scale");
  p = StallRelaxationParams{};
  p.resume_distance = 0.0;
  expectNamed(p, "stall_resume_distance");
  EXPECT_NO_THROW(StallRelaxationParams{}.validate());
}
