// The navigator's goal lifecycle (NavigationSupervisor) and watchdog (staleInputReason), every
// transition without ROS: planning cadence, blocked goal / route (wait), unreachable goal
// (planner_patience), stale inputs, oscillating / nothing admissible (controller_patience), waiting for
// people, goal reached, preemption and replacement.
#include <gtest/gtest.h>

#include <stdexcept>

#include "dwa_social/core/input_watchdog.h"
#include "dwa_social/core/navigation_supervisor.h"
#include "dwa_social/core/people_track.h"

using namespace dwa_social::core;

namespace
{
SupervisorParams params()
{
  SupervisorParams p;
  p.planner_frequency = 1.0;
  p.planner_patience = 5.0;
  p.controller_patience = 3.0;
  p.people_blocked_patience = 20.0;
  return p;
}

PlanResult result(PlanStatus status, double v = 0.0, double w = 0.0, const char* reason = "")
{
  PlanResult r;
  r.status = status;
  r.v = v;
  r.w = w;
  r.reason = reason;
  return r;
}

std::function<PlanResult()> returns(const PlanResult& r)
{
  return [r] { return r; };
}

std::function<PlanResult()> mustNotRun()
{
  return [] {
    ADD_FAILURE() << "the planner must not run in this cycle";
    return PlanResult();
  };
}
}  // namespace

TEST(NavigationSupervisor, RefusesBadParametersNamingThem)
{
  SupervisorParams p = params();
  p.controller_patience = 0.0;
  try
  {
    NavigationSupervisor s(p);
    FAIL() << "accepted controller_patience 0";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("controller_patience"), std::string::npos) << e.what();
  }
  p = params();
  p.planner_frequency = -1.0;
  EXPECT_THROW(NavigationSupervisor{ p }, std::invalid_argument);
}

TEST(NavigationSupervisor, StartMakesTheGoalActiveAndPlansAtOnce)
{
  NavigationSupervisor s(params());
  EXPECT_EQ(s.state(), GoalState::kIdle);
  s.start(100.0);
  EXPECT_EQ(s.state(), GoalState::kActive);
  EXPECT_TRUE(s.firstCycle());
  EXPECT_TRUE(s.planDue(100.0, false));
}

TEST(NavigationSupervisor, ReplansAtPlannerFrequencyOrWithoutAPlan)
{
  NavigationSupervisor s(params());
  s.start(100.0);
  EXPECT_EQ(s.onPlanAttempt(100.0, true, false, "", "").outcome, PlanDecision::Outcome::kPlanned);
  EXPECT_FALSE(s.planDue(100.5, true));
  EXPECT_TRUE(s.planDue(100.5, false));  // the plan was dropped: plan at once
  EXPECT_TRUE(s.planDue(101.0, true));   // 1 / planner_frequency later

  SupervisorParams p = params();
  p.planner_frequency = 0.0;  // only without a plan
  NavigationSupervisor once(p);
  once.start(0.0);
  once.onPlanAttempt(0.0, true, false, "", "");
  EXPECT_FALSE(once.planDue(1000.0, true));
  EXPECT_TRUE(once.planDue(1000.0, false));
}

TEST(NavigationSupervisor, FollowingDrivesAndReachingTheGoalSucceeds)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(0.0, true, false, "", "");
  const CycleDecision d = s.onCycle(0.1, "", true, returns(result(PlanStatus::kFollowing, 0.4, 0.1)));
  EXPECT_EQ(d.command, CycleDecision::Command::kDrive);
  EXPECT_DOUBLE_EQ(d.result.v, 0.4);
  EXPECT_DOUBLE_EQ(d.result.w, 0.1);
  EXPECT_TRUE(d.planned_command);
  EXPECT_EQ(d.state, GoalState::kActive);
  EXPECT_FALSE(s.firstCycle());
  const CycleDecision rot = s.onCycle(0.2, "", true, returns(result(PlanStatus::kRotatingToGoal, 0.0, 0.5)));
  EXPECT_EQ(rot.command, CycleDecision::Command::kDrive);
  const CycleDecision done = s.onCycle(0.3, "", true, returns(result(PlanStatus::kGoalReached)));
  EXPECT_EQ(done.command, CycleDecision::Command::kZero);
  EXPECT_EQ(done.state, GoalState::kSucceeded);
  EXPECT_EQ(s.state(), GoalState::kSucceeded);
}

TEST(NavigationSupervisor, UnreachableGoalAbortsAfterPlannerPatience)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  PlanDecision d = s.onPlanAttempt(0.0, false, false, "", "no path");
  EXPECT_EQ(d.outcome, PlanDecision::Outcome::kFailed);
  EXPECT_FALSE(d.abort);
  d = s.onPlanAttempt(4.9, false, false, "", "no path");
  EXPECT_FALSE(d.abort);
  EXPECT_EQ(s.state(), GoalState::kActive);
  d = s.onPlanAttempt(5.1, false, false, "", "no path");
  EXPECT_TRUE(d.abort);
  EXPECT_EQ(d.reason, "no global plan for planner_patience: no path");
  EXPECT_EQ(s.state(), GoalState::kAborted);
}

TEST(NavigationSupervisor, APlanResetsPlannerPatience)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(4.0, false, false, "", "x");
  s.onPlanAttempt(4.5, true, false, "", "");
  EXPECT_FALSE(s.onPlanAttempt(9.0, false, false, "", "x").abort);
  EXPECT_TRUE(s.onPlanAttempt(9.6, false, false, "", "x").abort);
}

TEST(NavigationSupervisor, BlockedGoalWaitsUpToPeopleBlockedPatience)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  PlanDecision d = s.onPlanAttempt(1.0, false, true, "a person at 0.30 m from the goal", "goal in lethal cell");
  EXPECT_EQ(d.outcome, PlanDecision::Outcome::kWaitingForPeople);
  EXPECT_TRUE(d.wait_began);
  EXPECT_TRUE(s.waitingForPeople());
  d = s.onPlanAttempt(2.0, false, true, "a person", "goal in lethal cell");
  EXPECT_FALSE(d.wait_began);  // logged once per wait
  // Standing without a plan while waiting is a valid command: no controller_patience abort.
  for (double t = 2.0; t < 20.0; t += 1.0)
  {
    const CycleDecision c = s.onCycle(t, "", false, mustNotRun());
    EXPECT_EQ(c.result.status, PlanStatus::kWaitingForPeople);
    EXPECT_EQ(c.command, CycleDecision::Command::kZero);
    EXPECT_FALSE(c.planned_command);
    EXPECT_EQ(c.state, GoalState::kActive);
  }
  EXPECT_FALSE(s.onPlanAttempt(20.9, false, true, "a person", "x").abort);  // 19.9 s of waiting
  d = s.onPlanAttempt(21.1, false, true, "a person", "goal in lethal cell");
  EXPECT_TRUE(d.abort);
  EXPECT_EQ(d.reason, "no global plan for people_blocked_patience (a person): goal in lethal cell");
  EXPECT_EQ(s.state(), GoalState::kAborted);
}

TEST(NavigationSupervisor, PlannerPatienceStartsWhenThePeopleWaitEnds)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(1.0, false, true, "2 people tracked", "x");
  s.onPlanAttempt(15.0, false, true, "2 people tracked", "x");  // longer than planner_patience
  PlanDecision d = s.onPlanAttempt(16.0, false, false, "", "x");  // they left: a plain failure now
  EXPECT_EQ(d.outcome, PlanDecision::Outcome::kFailed);
  EXPECT_FALSE(d.abort);
  EXPECT_FALSE(s.waitingForPeople());
  EXPECT_TRUE(s.onPlanAttempt(20.1, false, false, "", "x").abort);  // 5.1 s after the wait's last attempt
}

TEST(NavigationSupervisor, ANewWaitRestartsPeopleBlockedPatience)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(0.0, false, true, "p", "x");
  s.onPlanAttempt(15.0, true, false, "", "");  // a plan: the wait ends
  EXPECT_TRUE(s.onPlanAttempt(16.0, false, true, "p", "x").wait_began);
  EXPECT_FALSE(s.onPlanAttempt(30.0, false, true, "p", "x").abort);
}

TEST(NavigationSupervisor, NoPlanWithoutPeopleIsNoValidCommand)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(0.0, false, false, "", "no path");
  CycleDecision c = s.onCycle(2.9, "", false, mustNotRun());
  EXPECT_EQ(c.result.status, PlanStatus::kInvalidInput);
  EXPECT_EQ(c.result.reason, "waiting for a global plan");
  EXPECT_EQ(c.state, GoalState::kActive);
  c = s.onCycle(3.1, "", false, mustNotRun());
  EXPECT_EQ(c.state, GoalState::kAborted);
  EXPECT_EQ(c.reason, "no valid command for controller_patience: waiting for a global plan");
}

TEST(NavigationSupervisor, StaleInputsStopTheRobotAndAbortAfterControllerPatience)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(0.0, true, false, "", "");
  CycleDecision c = s.onCycle(1.0, "odom is 0.80 s old (odom_timeout 0.50 s)", true, mustNotRun());
  EXPECT_EQ(c.command, CycleDecision::Command::kZero);
  EXPECT_EQ(c.note, CycleDecision::Note::kWatchdog);
  EXPECT_EQ(c.result.reason, "odom is 0.80 s old (odom_timeout 0.50 s)");
  EXPECT_EQ(c.state, GoalState::kActive);
  EXPECT_TRUE(s.firstCycle());  // the planner did not run
  // Fresh again: drives, and controller_patience restarts.
  EXPECT_EQ(s.onCycle(2.0, "", true, returns(result(PlanStatus::kFollowing, 0.3))).command,
            CycleDecision::Command::kDrive);
  EXPECT_EQ(s.onCycle(4.9, "scan is old", true, mustNotRun()).state, GoalState::kActive);
  c = s.onCycle(5.1, "scan is old", true, mustNotRun());
  EXPECT_EQ(c.state, GoalState::kAborted);
  EXPECT_EQ(c.reason, "no valid command for controller_patience: scan is old");
  EXPECT_EQ(c.command, CycleDecision::Command::kZero);
}

TEST(NavigationSupervisor, OscillatingWithoutAnAdmissibleTrajectoryAbortsAfterControllerPatience)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(0.0, true, false, "", "");
  const PlanResult stuck =
      result(PlanStatus::kNoAdmissibleTrajectory, 0.0, 0.0, "every trajectory rejected: oscillation 120");
  double t = 0.1;
  for (; t < 3.0; t += 0.1)
  {
    const CycleDecision c = s.onCycle(t, "", true, returns(stuck));
    EXPECT_EQ(c.command, CycleDecision::Command::kZero);
    EXPECT_EQ(c.note, CycleDecision::Note::kZeroCommand);
    EXPECT_FALSE(c.planned_command);
    ASSERT_EQ(c.state, GoalState::kActive) << "t " << t;
  }
  const CycleDecision c = s.onCycle(3.05, "", true, returns(stuck));
  EXPECT_EQ(c.state, GoalState::kAborted);
  EXPECT_EQ(c.reason, "no valid command for controller_patience: every trajectory rejected: oscillation 120");
}

TEST(NavigationSupervisor, InvalidPlannerInputCountsAgainstControllerPatience)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(0.0, true, false, "", "");
  EXPECT_EQ(s.onCycle(3.5, "", true, returns(result(PlanStatus::kInvalidInput, 0, 0, "no robot pose"))).state,
            GoalState::kAborted);
}

TEST(NavigationSupervisor, WaitingForAPersonIsAValidCommand)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(0.0, true, false, "", "");
  for (double t = 0.5; t < 10.0; t += 0.5)
  {
    const CycleDecision c = s.onCycle(t, "", true, returns(result(PlanStatus::kWaitingForPeople, 0, 0, "a person")));
    EXPECT_EQ(c.command, CycleDecision::Command::kZero);
    EXPECT_EQ(c.note, CycleDecision::Note::kWaitingForPeople);
    EXPECT_TRUE(c.planned_command);
    ASSERT_EQ(c.state, GoalState::kActive);
  }
}

TEST(NavigationSupervisor, PreemptionAndReplacement)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(0.0, false, true, "p", "x");
  s.onCycle(0.1, "", true, returns(result(PlanStatus::kNoAdmissibleTrajectory)));
  EXPECT_FALSE(s.firstCycle());
  // A replacement goal: first cycle again, every patience restarts, the people wait is over.
  s.start(10.0);
  EXPECT_EQ(s.state(), GoalState::kActive);
  EXPECT_TRUE(s.firstCycle());
  EXPECT_FALSE(s.waitingForPeople());
  EXPECT_EQ(s.onCycle(12.9, "", true, returns(result(PlanStatus::kNoAdmissibleTrajectory))).state,
            GoalState::kActive);
  EXPECT_FALSE(s.onPlanAttempt(14.9, false, false, "", "x").abort);
  // Cancelled without a replacement.
  s.preempt();
  EXPECT_EQ(s.state(), GoalState::kPreempted);
  // A refused replacement goal aborts with its reason.
  s.start(20.0);
  s.abort("goal pose is not finite");
  EXPECT_EQ(s.state(), GoalState::kAborted);
  EXPECT_EQ(s.reason(), "goal pose is not finite");
  EXPECT_STREQ(toString(GoalState::kPreempted), "preempted");
}

// --- watchdog --------------------------------------------------------------------------------------
namespace
{
WatchdogInputs fresh(double now)
{
  WatchdogInputs in;
  in.have_odom = in.have_scan = true;
  in.odom_stamp = in.scan_stamp = now - 0.1;
  in.costmap_update_time = now - 0.2;
  return in;
}
}  // namespace

TEST(NavigationSupervisor, MakesRoomAfterMakeRoomAfterSecondsOfWaitingThenWaitsAgain)
{
  SupervisorParams p = params();
  p.make_room.after = 3.0;
  NavigationSupervisor s(p);
  s.start(0.0);
  EXPECT_FALSE(s.onPlanAttempt(1.0, false, true, "1 person tracked", "no path").make_room);  // the wait begins
  EXPECT_FALSE(s.onPlanAttempt(3.9, false, true, "1 person tracked", "no path").make_room);
  PlanDecision d = s.onPlanAttempt(4.0, false, true, "1 person tracked", "no path");
  EXPECT_EQ(d.outcome, PlanDecision::Outcome::kWaitingForPeople);
  EXPECT_TRUE(d.make_room);
  s.beginMakingRoom(4.0);
  EXPECT_TRUE(s.makingRoom());
  EXPECT_TRUE(s.waitingForPeople());
  // Making room: the planner drives to the point although there is no global plan.
  CycleDecision c = s.onCycle(4.1, "", false, returns(result(PlanStatus::kFollowing, 0.3, 0.2)));
  EXPECT_EQ(c.command, CycleDecision::Command::kDrive);
  EXPECT_TRUE(c.planned_command);
  EXPECT_DOUBLE_EQ(c.result.v, 0.3);
  EXPECT_FALSE(s.onPlanAttempt(5.0, false, true, "1 person tracked", "no path").make_room);  // once at a time
  // Reaching the point is no success of the goal: the robot stands and waits again.
  c = s.onCycle(6.0, "", false, returns(result(PlanStatus::kGoalReached)));
  EXPECT_EQ(c.state, GoalState::kActive);
  EXPECT_EQ(c.command, CycleDecision::Command::kZero);
  EXPECT_EQ(c.note, CycleDecision::Note::kMadeRoom);
  EXPECT_EQ(c.result.status, PlanStatus::kWaitingForPeople);
  EXPECT_EQ(c.result.reason, "made room; waiting for people");
  EXPECT_FALSE(s.makingRoom());
  c = s.onCycle(6.1, "", false, mustNotRun());  // standing, a valid command
  EXPECT_EQ(c.result.status, PlanStatus::kWaitingForPeople);
  // Still blocked make_room_after s after the drive ended: room again.
  EXPECT_FALSE(s.onPlanAttempt(8.9, false, true, "1 person tracked", "no path").make_room);
  EXPECT_TRUE(s.onPlanAttempt(9.0, false, true, "1 person tracked", "no path").make_room);
  // people_blocked_patience still counts from the start of the wait (1.0 s + 20 s).
  EXPECT_TRUE(s.onPlanAttempt(21.1, false, true, "1 person tracked", "no path").abort);
}

TEST(NavigationSupervisor, AGlobalPlanEndsMakingRoom)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(0.0, false, true, "p", "no path");
  ASSERT_TRUE(s.onPlanAttempt(3.0, false, true, "p", "no path").make_room);
  s.beginMakingRoom(3.0);
  EXPECT_EQ(s.onPlanAttempt(4.0, true, false, "", "").outcome, PlanDecision::Outcome::kPlanned);
  EXPECT_FALSE(s.makingRoom());
  EXPECT_FALSE(s.waitingForPeople());
  // The next cycle follows the goal's plan (have_plan): a goal reached now is the goal's.
  EXPECT_EQ(s.onCycle(4.1, "", true, returns(result(PlanStatus::kGoalReached))).state, GoalState::kSucceeded);
}

TEST(NavigationSupervisor, MakingRoomEndsWhenNothingIsDrivableOrAfterItsTimeout)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(0.0, false, true, "p", "no path");
  s.onPlanAttempt(3.0, false, true, "p", "no path");
  s.beginMakingRoom(3.0);
  CycleDecision c = s.onCycle(3.1, "", false, returns(result(PlanStatus::kNoAdmissibleTrajectory, 0, 0, "all refused")));
  EXPECT_EQ(c.note, CycleDecision::Note::kMadeRoom);
  EXPECT_EQ(c.result.reason, "cannot make room further (all refused); waiting for people");
  EXPECT_EQ(c.state, GoalState::kActive);  // a wait, not a controller_patience failure
  EXPECT_FALSE(s.makingRoom());
  ASSERT_TRUE(s.onPlanAttempt(6.2, false, true, "p", "no path").make_room);
  s.beginMakingRoom(6.2);
  s.onCycle(10.0, "", false, returns(result(PlanStatus::kFollowing, 0.1, 0.0)));
  c = s.onCycle(6.2 + NavigationSupervisor::kMakeRoomTimeout + 0.1, "", false, mustNotRun());
  EXPECT_EQ(c.result.reason, "made room for 10 s (the longest make-room drive); waiting for people");
  EXPECT_EQ(c.command, CycleDecision::Command::kZero);
  // A stale input stops a make-room drive like any other.
  ASSERT_TRUE(s.onPlanAttempt(19.5, false, true, "p", "no path").make_room);
  s.beginMakingRoom(19.5);
  c = s.onCycle(19.6, "odom is 0.8 s old", false, mustNotRun());
  EXPECT_EQ(c.note, CycleDecision::Note::kWatchdog);
  EXPECT_EQ(c.command, CycleDecision::Command::kZero);
}

TEST(NavigationSupervisor, NoRoomFoundOrMakeRoomAfterZero)
{
  NavigationSupervisor s(params());
  s.start(0.0);
  s.onPlanAttempt(0.0, false, true, "p", "no path");
  ASSERT_TRUE(s.onPlanAttempt(3.0, false, true, "p", "no path").make_room);
  s.makeRoomUnavailable(3.0);  // nobody near enough / no free direction: look again in 3 s
  EXPECT_FALSE(s.makingRoom());
  EXPECT_FALSE(s.onPlanAttempt(4.0, false, true, "p", "no path").make_room);
  EXPECT_TRUE(s.onPlanAttempt(6.0, false, true, "p", "no path").make_room);
  // A plain planning failure (nobody tracked) ends the wait and any making room.
  s.beginMakingRoom(6.0);
  EXPECT_EQ(s.onPlanAttempt(6.5, false, false, "", "no path").outcome, PlanDecision::Outcome::kFailed);
  EXPECT_FALSE(s.makingRoom());

  SupervisorParams off = params();
  off.make_room.after = 0.0;
  NavigationSupervisor never(off);
  never.start(0.0);
  for (double t = 0.0; t < 19.0; t += 1.0)
    EXPECT_FALSE(never.onPlanAttempt(t, false, true, "p", "no path").make_room);
  off.make_room.distance = -1.0;
  EXPECT_THROW(NavigationSupervisor{ off }, std::invalid_argument);
}

TEST(InputWatchdog, FreshInputsAllowDriving)
{
  EXPECT_EQ(staleInputReason(WatchdogParams{}, fresh(100.0), 100.0), "");
}

TEST(InputWatchdog, NamesTheFirstStaleInput)
{
  const WatchdogParams p;
  WatchdogInputs in = fresh(100.0);
  in.have_odom = false;
  in.odom_topic = "/odom";
  EXPECT_EQ(staleInputReason(p, in, 100.0), "no odom received on '/odom'");
  in = fresh(100.0);
  in.odom_stamp = 99.0;
  EXPECT_EQ(staleInputReason(p, in, 100.0), "odom is 1.00 s old (odom_timeout 0.50 s)");
  in.odom_stamp = 101.0;  // from the future
  EXPECT_EQ(staleInputReason(p, in, 100.0), "odom is -1.00 s old (odom_timeout 0.50 s)");
  in = fresh(100.0);
  in.have_scan = false;
  EXPECT_EQ(staleInputReason(p, in, 100.0), "no scan received on 'scan'");
  in = fresh(100.0);
  in.scan_stamp = 99.0;
  EXPECT_EQ(staleInputReason(p, in, 100.0), "scan is 1.00 s old (scan_timeout 0.50 s)");
  WatchdogParams no_scan = p;
  no_scan.scan_timeout = 0.0;
  EXPECT_EQ(staleInputReason(no_scan, in, 100.0), "");
  in = fresh(100.0);
  in.costmap_update_time = 0.0;
  EXPECT_EQ(staleInputReason(p, in, 100.0), "local costmap not updated yet (waiting for TF / the first update)");
  in.costmap_update_time = 98.5;
  EXPECT_EQ(staleInputReason(p, in, 100.0), "local costmap is 1.50 s old (costmap_timeout 1.00 s)");
}

TEST(InputWatchdog, PeopleSilenceCountsOnlyOnceTheTrackerWasHeard)
{
  const WatchdogParams p;
  WatchdogInputs in = fresh(100.0);
  in.people_received = 10.0;
  EXPECT_EQ(staleInputReason(p, in, 100.0), "");  // never heard: no people watchdog
  in.have_people = true;
  EXPECT_EQ(staleInputReason(p, in, 100.0), "no people on 'people' for 90.00 s (people_watchdog_timeout 0.50 s)");
  in.people_received = 99.8;
  EXPECT_EQ(staleInputReason(p, in, 100.0), "");
  WatchdogParams off = p;
  off.people_watchdog_timeout = 0.0;
  in.people_received = 10.0;
  EXPECT_EQ(staleInputReason(off, in, 100.0), "");
}

// --- people track ----------------------------------------------------------------------------------
TEST(PeopleTrack, AgesThePeopleAndDropsOldMessages)
{
  PeopleTrack track;
  EXPECT_FALSE(track.received());
  EXPECT_TRUE(track.at(0.0, 1.0).empty());
  track.set({ { 1.0, 2.0, 0.5, 0.0 }, { 3.0, 4.0, 0.0, 0.0 } }, 10.0, 10.05);
  EXPECT_TRUE(track.received());
  EXPECT_DOUBLE_EQ(track.lastReceived(), 10.05);
  bool too_old = true;
  const auto people = track.at(10.3, 1.0, &too_old);
  EXPECT_FALSE(too_old);
  ASSERT_EQ(people.size(), 2u);
  EXPECT_NEAR(people[0].age, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(people[1].state.x, 3.0);
  EXPECT_TRUE(track.at(11.5, 1.0, &too_old).empty());
  EXPECT_TRUE(too_old);
  EXPECT_TRUE(track.at(8.5, 1.0, &too_old).empty());  // from the future by more than the timeout
  EXPECT_TRUE(too_old);
  track.set({}, 12.0, 12.0);  // nobody
  EXPECT_TRUE(track.at(12.1, 1.0, &too_old).empty());
  EXPECT_FALSE(too_old);
}
