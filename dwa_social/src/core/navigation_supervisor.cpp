#include "dwa_social/core/navigation_supervisor.h"

#include <string>

#include "dwa_social/core/validation.h"

namespace dwa_social
{
namespace core
{
void SupervisorParams::validate() const
{
  requireParam(planner_frequency >= 0.0, "planner_frequency", planner_frequency, ">= 0 (Hz)");
  requireParam(controller_patience > 0.0, "controller_patience", controller_patience, "> 0 (s)");
  requireParam(planner_patience > 0.0, "planner_patience", planner_patience, "> 0 (s)");
  requireParam(people_blocked_patience > 0.0, "people_blocked_patience", people_blocked_patience, "> 0 (s)");
  make_room.validate();
}

const char* toString(GoalState state)
{
  switch (state)
  {
    case GoalState::kIdle:
      return "idle";
    case GoalState::kActive:
      return "active";
    case GoalState::kSucceeded:
      return "succeeded";
    case GoalState::kAborted:
      return "aborted";
    case GoalState::kPreempted:
      return "preempted";
  }
  return "unknown";
}

NavigationSupervisor::NavigationSupervisor(const SupervisorParams& params) : params_(params)
{
  params_.validate();
}

void NavigationSupervisor::start(double now)
{
  state_ = GoalState::kActive;
  reason_.clear();
  first_cycle_ = true;
  waiting_for_people_ = false;
  making_room_ = false;
  last_plan_ok_ = now;
  last_valid_cmd_ = now;
}

void NavigationSupervisor::beginMakingRoom(double now)
{
  making_room_ = true;
  make_room_since_ = now;
}

void NavigationSupervisor::makeRoomUnavailable(double now)
{
  making_room_ = false;
  make_room_mark_ = now;
}

void NavigationSupervisor::preempt()
{
  state_ = GoalState::kPreempted;
  reason_ = "goal cancelled";
}

void NavigationSupervisor::abort(const std::string& reason)
{
  state_ = GoalState::kAborted;
  reason_ = reason;
}

bool NavigationSupervisor::planDue(double now, bool have_plan) const
{
  if (!have_plan)
    return true;
  return params_.planner_frequency > 0.0 && now - last_plan_try_ >= 1.0 / params_.planner_frequency;
}

PlanDecision NavigationSupervisor::onPlanAttempt(double now, bool planned, bool people_block, const std::string& who,
                                                 const std::string& reason)
{
  PlanDecision d;
  last_plan_try_ = now;
  if (planned)
  {
    last_plan_ok_ = now;
    waiting_for_people_ = false;
    making_room_ = false;  // the goal is reachable again: follow its plan
    d.outcome = PlanDecision::Outcome::kPlanned;
    return d;
  }
  if (people_block)
  {
    // People on the goal or across the route (a person in a door) are no reason to give up nor to drive
    // at them: wait, replan at planner_frequency, abort only after people_blocked_patience.
    d.outcome = PlanDecision::Outcome::kWaitingForPeople;
    if (!waiting_for_people_)
    {
      d.wait_began = true;
      people_wait_since_ = now;
      make_room_mark_ = now;
    }
    waiting_for_people_ = true;
    d.make_room = !making_room_ && params_.make_room.enabled() && now - make_room_mark_ >= params_.make_room.after;
    // planner_patience for a plain failure starts only when the wait for people ends (the person who
    // left may still be in the global costmap for a moment).
    last_plan_ok_ = now;
    if (now - people_wait_since_ > params_.people_blocked_patience)
    {
      d.abort = true;
      d.reason = "no global plan for people_blocked_patience (" + who + "): " + reason;
    }
  }
  else
  {
    d.outcome = PlanDecision::Outcome::kFailed;
    waiting_for_people_ = false;
    making_room_ = false;
    if (now - last_plan_ok_ > params_.planner_patience)
    {
      d.abort = true;
      d.reason = "no global plan for planner_patience: " + reason;
    }
  }
  if (d.abort)
    abort(d.reason);
  return d;
}

CycleDecision NavigationSupervisor::onCycle(double now, const std::string& stale, bool have_plan,
                                            const std::function<PlanResult()>& control)
{
  CycleDecision d;
  PlanResult& r = d.result;
  if (!stale.empty())
  {
    d.note = CycleDecision::Note::kWatchdog;
    r.reason = stale;  // status kInvalidInput: no valid command
  }
  else if (making_room_)
  {
    // Driving to the make-room point: the planner runs towards it; its end (or trouble) means wait again.
    r = now - make_room_since_ > kMakeRoomTimeout ? PlanResult() : control();
    first_cycle_ = false;
    if (r.status == PlanStatus::kFollowing || r.status == PlanStatus::kRotatingToGoal ||
        r.status == PlanStatus::kWaitingForPeople)
    {
      d.command = r.status == PlanStatus::kWaitingForPeople ? CycleDecision::Command::kZero
                                                            : CycleDecision::Command::kDrive;
      d.planned_command = true;
    }
    else
    {
      const std::string why = r.status == PlanStatus::kGoalReached ?
                                  "made room" :
                                  (now - make_room_since_ > kMakeRoomTimeout ?
                                       "made room for " + std::to_string(static_cast<int>(kMakeRoomTimeout)) +
                                           " s (the longest make-room drive)" :
                                       "cannot make room further (" + r.reason + ")");
      making_room_ = false;
      make_room_mark_ = now;
      r = PlanResult();
      r.status = PlanStatus::kWaitingForPeople;
      r.reason = why + "; waiting for people";
      d.note = CycleDecision::Note::kMadeRoom;
    }
    last_valid_cmd_ = now;
  }
  else if (!have_plan)
  {
    r.reason = "waiting for a global plan";
    if (waiting_for_people_)
    {
      r.status = PlanStatus::kWaitingForPeople;  // a valid stop, not a failure
      last_valid_cmd_ = now;
    }
  }
  else
  {
    r = control();
    first_cycle_ = false;
    switch (r.status)
    {
      case PlanStatus::kGoalReached:
        d.state = state_ = GoalState::kSucceeded;
        d.reason = reason_ = "goal reached";
        return d;
      case PlanStatus::kFollowing:
      case PlanStatus::kRotatingToGoal:
        d.command = CycleDecision::Command::kDrive;
        d.planned_command = true;
        last_valid_cmd_ = now;
        break;
      case PlanStatus::kWaitingForPeople:
        // Stopping for a person is a valid command: it does not count against controller_patience.
        d.planned_command = true;
        d.note = CycleDecision::Note::kWaitingForPeople;
        last_valid_cmd_ = now;
        break;
      case PlanStatus::kNoAdmissibleTrajectory:
      case PlanStatus::kInvalidInput:
        d.note = CycleDecision::Note::kZeroCommand;
        break;
    }
  }
  const bool valid = r.status == PlanStatus::kFollowing || r.status == PlanStatus::kRotatingToGoal ||
                     r.status == PlanStatus::kWaitingForPeople;
  if (!valid && now - last_valid_cmd_ > params_.controller_patience)
  {
    d.command = CycleDecision::Command::kZero;
    abort("no valid command for controller_patience: " + r.reason);
    d.reason = reason_;
  }
  d.state = state_;
  return d;
}

}  // namespace core
}  // namespace dwa_social
