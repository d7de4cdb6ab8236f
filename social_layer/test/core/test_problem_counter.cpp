// One throttle per problem kind (core::ProblemCounter): a second kind of problem within the period is
// reported (ROS_WARN_THROTTLE's one throttle per call site hid it), repeats of one kind are counted.
#include <gtest/gtest.h>

#include "social_layer/core/problem_counter.h"

using social_layer::core::ProblemCounter;

TEST(ProblemCounter, EachKindHasItsOwnThrottle)
{
  ProblemCounter c(5.0);
  EXPECT_TRUE(c.count("too_fast", 100.0).due);
  EXPECT_TRUE(c.count("too_far", 100.5).due) << "a second kind within the period was hidden";
  EXPECT_FALSE(c.count("too_fast", 101.0).due);
  EXPECT_FALSE(c.count("too_far", 101.0).due);
}

TEST(ProblemCounter, RepeatsAreCountedAndReportedOncePerPeriod)
{
  ProblemCounter c(5.0);
  EXPECT_EQ(c.count("k", 10.0, 2).since_last, 2u);
  for (int i = 0; i < 9; ++i)
    EXPECT_FALSE(c.count("k", 10.5 + 0.5 * i).due);
  const ProblemCounter::Report r = c.count("k", 15.0, 3);
  EXPECT_TRUE(r.due);
  EXPECT_EQ(r.since_last, 12u);  // 9 silent + these 3
  EXPECT_EQ(r.total, 14u);
  EXPECT_EQ(c.total("k"), 14u);
  EXPECT_EQ(c.total("other"), 0u);
  EXPECT_FALSE(c.count("k", 16.0).due);
  EXPECT_EQ(c.count("k", 16.0).since_last, 2u);
}

TEST(ProblemCounter, ClockGoingBackNeverSilencesAKind)
{
  ProblemCounter c(5.0);
  EXPECT_TRUE(c.count("k", 1000.0).due);
  EXPECT_TRUE(c.count("k", 10.0).due);
  EXPECT_FALSE(c.count("k", 11.0).due);
}
