// The first-order hold between DWA commands (CommandSmoother), ROS-free.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "dwa_social/core/command_smoother.h"

using namespace dwa_social::core;

namespace
{
//! Both components of a published command (`what` names the step in a failure message).
void expectCommand(const VelocityCommand& c, double v, double w, const char* what)
{
  EXPECT_DOUBLE_EQ(c.v, v) << what;
  EXPECT_DOUBLE_EQ(c.w, w) << what;
}
}  // namespace

TEST(CommandSmoother, SubstepsAreWholeMultiplesOfTheControllerFrequency)
{
  EXPECT_EQ(smoothingSubsteps(10.0, 10.0), 1);
  EXPECT_EQ(smoothingSubsteps(10.0, 20.0), 2);
  EXPECT_EQ(smoothingSubsteps(5.0, 50.0), 10);
  for (double bad : { 15.0, 5.0, 0.0, -20.0, 250.0, std::numeric_limits<double>::quiet_NaN() })
  {
    try
    {
      smoothingSubsteps(10.0, bad);
      ADD_FAILURE() << "accepted smoothing_frequency " << bad;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find("smoothing_frequency"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(CommandSmoother(0), std::invalid_argument);
}

TEST(CommandSmoother, OneSubstepHoldsThePlannersCommand)
{
  CommandSmoother s(1);
  ASSERT_TRUE(s.setTarget(0.4, 1.0));
  expectCommand(s.next(), 0.4, 1.0, "the planner's command at once");
  expectCommand(s.next(), 0.4, 1.0, "no new target: held");
}

TEST(CommandSmoother, RampsFromTheLastPublishedCommandAndEndsExactlyOnTheTarget)
{
  CommandSmoother s(2);
  ASSERT_TRUE(s.setTarget(0.4, 1.0));
  expectCommand(s.next(), 0.2, 0.5, "half way");
  expectCommand(s.next(), 0.4, 1.0, "end of the ramp");
  EXPECT_DOUBLE_EQ(s.next().w, 1.0);  // past the ramp: the target
  // A new target in mid-ramp starts from what was published last, not from the old target.
  ASSERT_TRUE(s.setTarget(0.4, 0.0));
  EXPECT_DOUBLE_EQ(s.next().w, 0.5);
  ASSERT_TRUE(s.setTarget(0.4, -1.0));
  EXPECT_DOUBLE_EQ(s.next().w, -0.25);
  EXPECT_DOUBLE_EQ(s.next().w, -1.0);
}

TEST(CommandSmoother, StopIsImmediateAndTheNextRampStartsFromRest)
{
  CommandSmoother s(2);
  s.setTarget(0.5, 0.8);
  s.next();
  s.next();
  s.stop();
  EXPECT_DOUBLE_EQ(s.last().v, 0.0);
  EXPECT_DOUBLE_EQ(s.last().w, 0.0);
  EXPECT_DOUBLE_EQ(s.next().v, 0.0);  // stays stopped without a new target
  s.setTarget(0.5, 0.8);
  EXPECT_DOUBLE_EQ(s.next().v, 0.25);
}

TEST(CommandSmoother, RefusesANonFiniteCommandAndKeepsTheRamp)
{
  CommandSmoother s(2);
  s.setTarget(0.4, 0.4);
  EXPECT_FALSE(s.setTarget(std::numeric_limits<double>::quiet_NaN(), 0.0));
  EXPECT_FALSE(s.setTarget(0.1, std::numeric_limits<double>::infinity()));
  EXPECT_DOUBLE_EQ(s.next().w, 0.2);
  EXPECT_DOUBLE_EQ(s.next().w, 0.4);
}

namespace
{
// RMS of the second finite difference of x sampled every dt (units of x per s^2).
double rmsSecondDerivative(const std::vector<double>& x, double dt)
{
  double sum = 0.0;
  for (std::size_t i = 2; i < x.size(); ++i)
  {
    const double d2 = (x[i] - 2.0 * x[i - 1] + x[i - 2]) / (dt * dt);
    sum += d2 * d2;
  }
  return std::sqrt(sum / static_cast<double>(x.size() - 2));
}

// The turn rate of an acceleration-limited base (social_sim's: 3 rad/s^2, 0.05 s steps) fed the
// commands of a swerve chosen at 10 Hz within a 2 rad/s^2 dynamic window, with `substeps` per period.
std::vector<double> baseTurnRate(int substeps)
{
  const std::vector<double> planned = { 0.0, 0.2, 0.4, 0.6, 0.8, 0.8, 0.6, 0.4, 0.2, 0.0, -0.2, -0.4,
                                        -0.4, -0.2, 0.0, 0.0, 0.0, 0.0 };
  const double period = 0.1, base_dt = 0.05, base_accel = 3.0;
  CommandSmoother s(substeps);
  std::vector<double> w_base;
  double w = 0.0, cmd = 0.0;
  const int base_steps_per_substep = static_cast<int>(std::lround(period / substeps / base_dt));
  for (double target : planned)
  {
    s.setTarget(0.4, target);
    for (int k = 0; k < substeps; ++k)
    {
      cmd = s.next().w;
      for (int j = 0; j < std::max(1, base_steps_per_substep); ++j)
      {
        w += std::clamp(cmd - w, -base_accel * base_dt, base_accel * base_dt);
        w_base.push_back(w);
      }
    }
  }
  return w_base;
}
}  // namespace

TEST(CommandSmoother, ASmoothedSwerveHasLessThanHalfTheBasesAngularJerk)
{
  // Held at 10 Hz, each 0.2 rad/s step is reached in one 0.05 s base step and held for the next: the
  // base's angular acceleration jumps 0 <-> 4 rad/s^2 every step. Ramped at 20 Hz it is 2 rad/s^2
  // across the period and changes only where the swerve does.
  const std::vector<double> held = baseTurnRate(1), smoothed = baseTurnRate(2);
  ASSERT_EQ(held.size(), smoothed.size());
  const double jerk_held = rmsSecondDerivative(held, 0.05), jerk_smoothed = rmsSecondDerivative(smoothed, 0.05);
  EXPECT_GT(jerk_held, 30.0);
  std::printf("angular jerk RMS: held %.1f, smoothed %.1f rad/s^3\n", jerk_held, jerk_smoothed);
  EXPECT_LT(jerk_smoothed, 0.5 * jerk_held) << "held " << jerk_held << ", smoothed " << jerk_smoothed;
  // The smoothed base ends the swerve where the held one does (no drift from the planner's commands).
  EXPECT_NEAR(held.back(), smoothed.back(), 1e-9);
}
