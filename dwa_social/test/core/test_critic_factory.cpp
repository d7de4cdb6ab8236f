// Critics as configuration: the default list is today's objective in today's order, a list may drop or
// reorder critics, unknown and repeated names are refused naming them, a live retune keeps the critics
// (their memory) and a changed list rebuilds them; ScoreTable::runnerUp for the ~critic_scores_runner_up
// breakdown.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "dwa_social/core/critic_factory.h"
#include "dwa_social/core/planner.h"
#include "social_layer/core/costmap.h"

using namespace dwa_social::core;

namespace
{
std::vector<std::string> names(const Planner& planner)
{
  std::vector<std::string> out;
  for (std::size_t c = 0; c < planner.scorer().size(); ++c)
    out.push_back(planner.scorer().critic(c).name());
  return out;
}

std::string errorOf(const PlannerParams& p)
{
  try
  {
    p.validate();
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CriticFactory, DefaultListIsTodaysObjectiveInTodaysOrder)
{
  const std::vector<std::string> expected = { "oscillation", "heading", "clearance", "velocity", "social",
                                              "path", "predicted_social", "smoothness", "passing", "progress" };
  EXPECT_EQ(PlannerParams().critics, expected);
  const PlannerParams p;
  const Planner planner(p);
  EXPECT_EQ(names(planner), expected);
  // Each critic's weight is its scale.
  EXPECT_DOUBLE_EQ(planner.scorer().critic(1).weight(), p.weights.heading);
  EXPECT_DOUBLE_EQ(planner.scorer().critic(4).weight(), p.weights.social);
  EXPECT_DOUBLE_EQ(planner.scorer().critic(9).weight(), p.weights.progress);
  EXPECT_DOUBLE_EQ(planner.scorer().critic(0).weight(), 0.0);  // oscillation only rejects
}

TEST(CriticFactory, UnknownOrRepeatedCriticsAreRefusedByName)
{
  PlannerParams p;
  p.critics = { "heading", "PathAlign" };
  const std::string e = errorOf(p);
  EXPECT_NE(e.find("critics"), std::string::npos) << e;
  EXPECT_NE(e.find("'PathAlign'"), std::string::npos) << e;
  EXPECT_NE(e.find("predicted_social"), std::string::npos) << e;  // the known ones are listed
  EXPECT_THROW(Planner{ p }, std::invalid_argument);
  p.critics = { "heading", "velocity", "heading" };
  EXPECT_NE(errorOf(p).find("'heading' is listed twice"), std::string::npos) << errorOf(p);
  EXPECT_THROW(makeCritic("nope", PlannerParams()), std::invalid_argument);
  EXPECT_THROW(criticScale("nope", PlannerParams()), std::invalid_argument);
  p.critics = {};  // no critic at all is allowed: every admissible trajectory scores 0, the first wins
  EXPECT_EQ(errorOf(p), "");
}

TEST(CriticFactory, AListDropsAndReordersCritics)
{
  PlannerParams p;
  p.critics = { "velocity", "heading", "clearance" };  // no social critics: the stall relaxation must cope
  Planner planner(p);
  planner.setFootprint(social_layer::core::makeCircularFootprint(0.2));
  EXPECT_EQ(names(planner), p.critics);
  social_layer::core::Costmap m(100, 100, 0.05, 0.0, 0.0);
  planner.setGoal(Pose2{ 4.0, 2.5, 0.0 });
  const PlanResult r = planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.3, 0.0, m.view());
  EXPECT_EQ(r.status, PlanStatus::kFollowing);
  EXPECT_GT(r.v, 0.3);
  EXPECT_EQ(planner.table().critics(), 3u);
}

TEST(CriticFactory, RetuneKeepsTheCriticsAndANewListRebuildsThem)
{
  PlannerParams p;
  Planner planner(p);
  const Critic* heading = &planner.scorer().critic(1);
  p.weights.heading = 2.0;
  p.carrot_distance = 2.5;
  planner.setParams(p);
  EXPECT_EQ(&planner.scorer().critic(1), heading);  // the same object: memory kept
  EXPECT_DOUBLE_EQ(heading->weight(), 2.0);
  p.critics = { "path", "heading" };
  planner.setParams(p);
  EXPECT_EQ(names(planner), p.critics);
  EXPECT_DOUBLE_EQ(planner.scorer().critic(1).weight(), 2.0);
  p.critics = { "path", "bogus" };
  EXPECT_THROW(planner.setParams(p), std::invalid_argument);
  EXPECT_EQ(names(planner), (std::vector<std::string>{ "path", "heading" }));  // kept
}

TEST(CriticFactory, ConfigureAppliesEachCriticsScale)
{
  PlannerParams p;
  for (const std::string& name : knownCritics())
  {
    auto critic = makeCritic(name, p);
    EXPECT_EQ(critic->name(), name);
    EXPECT_DOUBLE_EQ(critic->weight(), criticScale(name, p)) << name;
  }
  p.weights.passing = 7.0;
  auto passing = makeCritic("passing", PlannerParams());
  configureCritic(*passing, p);
  EXPECT_DOUBLE_EQ(passing->weight(), 7.0);
}

TEST(ScoreTable, RunnerUpIsTheBestAdmissibleCandidateBesidesTheChosen)
{
  PlannerParams p;
  Planner planner(p);
  planner.setFootprint(social_layer::core::makeCircularFootprint(0.2));
  social_layer::core::Costmap m(100, 100, 0.05, 0.0, 0.0);
  planner.setGoal(Pose2{ 4.0, 2.5, 0.0 });
  const PlanResult r = planner.computeVelocityCommands(Pose2{ 1.0, 2.5, 0.0 }, 0.3, 0.0, m.view());
  const ScoreTable& t = planner.table();
  const int second = t.runnerUp(r.best);
  ASSERT_GE(second, 0);
  EXPECT_NE(second, r.best);
  EXPECT_FALSE(t.rejected(static_cast<std::size_t>(second)));
  for (std::size_t i = 0; i < t.candidates(); ++i)
  {
    if (!t.rejected(i) && static_cast<int>(i) != r.best)
    {
      EXPECT_LE(t.total(i), t.total(static_cast<std::size_t>(second)));
    }
  }
  ScoreTable empty;
  empty.reset(3, 2);
  EXPECT_EQ(empty.runnerUp(-1), -1);
  EXPECT_EQ(empty.runnerUp(0), -1);  // nothing admissible scored
}
