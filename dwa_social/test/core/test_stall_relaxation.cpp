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

// `seconds` of 10 Hz cycles of a robot driving at 0.5 m/s (never a standstill) whose goal distance
// goes linearly from `from` to `to` m.
double driveFor(StallRelaxation& s, double seconds, double from, double to, bool following = true)
{
  double scale = s.scale();
  const int n = static_cast<int>(seconds * 10.0 + 0.5);
  for (int k = 0; k < n; ++k)
    scale = s.update(0.1, following, 0.5, Pose2{ 0.05 * k, 0.0, 0.0 }, from + (to - from) * (k + 1) / n);
  return scale;
}

StallRelaxationParams withProgress()
{
  StallRelaxationParams p;
  p.progress_time = 8.0;
  p.progress_distance = 0.5;
  p.min_scale = 0.125;  // a floor three steps down
  return p;
}
}  // namespace

TEST(StallRelaxation, RelaxesStepByStepWhileStalledDownToTheFloor)
{
  StallRelaxation s;  // 5 s, x0.5, floor 0.03125
  const Pose2 here{ 1.0, 2.0, 0.0 };
  EXPECT_DOUBLE_EQ(runFor(s, 4.9, true, 0.0, here), 1.0);
  EXPECT_DOUBLE_EQ(runFor(s, 0.1, true, 0.0, here), 0.5);
  EXPECT_DOUBLE_EQ(runFor(s, 5.0, true, 0.01, here), 0.25);  // creeping below stall_speed counts
  EXPECT_DOUBLE_EQ(runFor(s, 5.0, true, 0.0, here), 0.125);
  EXPECT_DOUBLE_EQ(runFor(s, 5.0, true, 0.0, here), 0.0625);
  EXPECT_DOUBLE_EQ(runFor(s, 5.0, true, 0.0, here), 0.03125);
  EXPECT_DOUBLE_EQ(runFor(s, 20.0, true, 0.0, here), 0.03125);  // never below the floor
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
  p.progress_time = 0.0;
  StallRelaxation s(p);
  EXPECT_DOUBLE_EQ(runFor(s, 60.0, true, 0.0, Pose2{}), 1.0);
}

TEST(StallRelaxation, LoopingWithoutProgressRelaxesStepByStepAndProgressUndoesOneStepPerDistance)
{
  StallRelaxation s(withProgress());  // 8 s, 0.5 m, x0.5, floor 0.125
  // moving all the time (no standstill); the first cycle sets the mark, then 8 s without progress
  EXPECT_DOUBLE_EQ(driveFor(s, 8.0, 10.0, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(driveFor(s, 0.1, 10.0, 10.0), 0.5);
  EXPECT_EQ(s.progressSteps(), 1);
  EXPECT_DOUBLE_EQ(driveFor(s, 8.0, 10.0, 9.6), 0.25);  // 0.4 m is not progress_distance
  EXPECT_DOUBLE_EQ(driveFor(s, 8.0, 9.6, 10.5), 0.125);  // nor is moving away
  EXPECT_DOUBLE_EQ(driveFor(s, 30.0, 10.5, 10.5), 0.125);  // never below the floor
  EXPECT_EQ(s.progressSteps(), 3);
  // progress against the mark (10.0 m): each 0.5 m undoes one step
  EXPECT_DOUBLE_EQ(driveFor(s, 1.0, 10.5, 9.5), 0.25);
  EXPECT_DOUBLE_EQ(driveFor(s, 1.0, 9.5, 9.0), 0.5);
  EXPECT_DOUBLE_EQ(driveFor(s, 1.0, 9.0, 8.5), 1.0);
  EXPECT_FALSE(s.relaxed());
}

TEST(StallRelaxation, SteadyProgressWaitingOrAnUnknownDistanceNeverRelaxes)
{
  StallRelaxation s(withProgress());
  EXPECT_DOUBLE_EQ(driveFor(s, 40.0, 20.0, 0.0), 1.0);  // 0.5 m/s toward the goal
  StallRelaxation w(withProgress());
  EXPECT_DOUBLE_EQ(driveFor(w, 60.0, 10.0, 10.0, false), 1.0);  // waiting for people is not a loop
  StallRelaxation u(withProgress());
  for (int k = 0; k < 600; ++k)
    u.update(0.1, true, 0.5, Pose2{ 0.05 * k, 0.0, 0.0 });  // the host knows no distance
  EXPECT_DOUBLE_EQ(u.scale(), 1.0);
  StallRelaxationParams p = withProgress();
  p.progress_time = 0.0;  // off
  StallRelaxation off(p);
  EXPECT_DOUBLE_EQ(driveFor(off, 60.0, 10.0, 10.0), 1.0);
}

TEST(StallRelaxation, NoProgressAndStandstillMultiplyAndANewGoalOrAForbiddingHostRestores)
{
  StallRelaxation s(withProgress());
  driveFor(s, 8.1, 10.0, 10.0);  // one no-progress step
  EXPECT_DOUBLE_EQ(s.scale(), 0.5);
  EXPECT_DOUBLE_EQ(runFor(s, 5.0, true, 0.0, Pose2{}), 0.25);  // and a standstill step (no distance: 5 s of it)
  s.reset();
  EXPECT_DOUBLE_EQ(s.scale(), 1.0);
  EXPECT_EQ(s.progressSteps(), 0);
  driveFor(s, 8.0, 10.0, 10.0);
  EXPECT_DOUBLE_EQ(s.scale(), 1.0) << "the first cycle after a reset only sets the mark";
  driveFor(s, 0.1, 10.0, 10.0);
  EXPECT_DOUBLE_EQ(s.scale(), 0.5);
  s.allow(false);  // a person on the goal
  EXPECT_DOUBLE_EQ(s.scale(), 1.0);
  EXPECT_DOUBLE_EQ(driveFor(s, 30.0, 10.0, 10.0), 1.0);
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
  p = StallRelaxationParams{};
  p.progress_time = -1.0;
  expectNamed(p, "stall_progress_time");
  p = StallRelaxationParams{};
  p.progress_distance = 0.0;
  expectNamed(p, "stall_progress_distance");
  EXPECT_NO_THROW(StallRelaxationParams{}.validate());
}
