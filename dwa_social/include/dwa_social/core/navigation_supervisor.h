// The navigator's goal lifecycle as a ROS-free state machine: when to (re)plan globally, what a failed
// global plan means (people block the goal or the route: wait up to people_blocked_patience; otherwise
// retry up to planner_patience), what each control cycle commands (watchdog stop, no plan yet, the
// planner's result) and when the goal ends (reached, controller_patience without a valid command,
// preempted, refused), and when to make room for a person who waits for the robot in turn (make_room.h:
// after make_room_after s of waiting the glue drives to a point make_room picks, then waits there). Times
// are seconds of one clock (ROS time in the navigator). The glue asks, does
// the I/O (TF, costmaps, planners, publishing, the action server) and reports back; every decision is here.
//
//   kIdle --start--> kActive --goal reached--> kSucceeded      (kActive: following, waiting or making room)
//                      |  \--patience / refused--> kAborted
//                      \--cancel--> kPreempted          (start() again from any state: a new goal)
#pragma once

#include <functional>
#include <string>

#include "dwa_social/core/make_room.h"
#include "dwa_social/core/planner.h"

namespace dwa_social
{
namespace core
{
struct SupervisorParams
{
  double planner_frequency = 1.0;  // Hz, global replanning while following; 0 = only without a plan, >= 0
  double planner_patience = 5.0;  // s without a global plan (nobody blocking) before aborting, > 0
  double controller_patience = 5.0;  // s without a valid command before aborting, > 0
  double people_blocked_patience = 60.0;  // s of waiting while people block the goal / route, > 0
  MakeRoomParams make_room;  // make_room_after (when), make_room_distance (where: make_room.h)
  //! @throws std::invalid_argument naming the parameter.
  void validate() const;
};

enum class GoalState
{
  kIdle,  // no goal yet
  kActive,  // planning and driving
  kSucceeded,  // goal reached
  kAborted,  // patience exhausted or the goal refused (reason())
  kPreempted,  // cancelled without a replacement
};
const char* toString(GoalState state);

//! What a global planning attempt means for the goal.
struct PlanDecision
{
  enum class Outcome
  {
    kPlanned,  // a plan exists (new or kept): follow it
    kWaitingForPeople,  // no plan, people block the goal or the route: drop the plan, stand, replan later
    kFailed,  // no plan, nobody blocking: keep the followed plan unless it is blocked, replan later
  };
  Outcome outcome = Outcome::kPlanned;
  bool wait_began = false;  // kWaitingForPeople and the previous attempt was no wait (log it once)
  bool make_room = false;  // kWaitingForPeople for make_room_after s: look for room (beginMakingRoom or
                           // makeRoomUnavailable)
  bool abort = false;  // the goal is aborted (reason)
  std::string reason;
};

//! What one control cycle commands and whether the goal ends.
struct CycleDecision
{
  enum class Command
  {
    kZero,
    kDrive,  // result.v, result.w
  };
  enum class Note
  {
    kNone,
    kWatchdog,  // stopped by stale inputs (result.reason)
    kWaitingForPeople,  // planner waits for a person (info)
    kMadeRoom,  // making room ended (reached, timed out or not drivable): waiting again (info, reason)
    kZeroCommand,  // the planner found nothing admissible / had invalid input (warning)
  };
  PlanResult result;  // the planner's result, or the stop made by the supervisor (status, reason)
  Command command = Command::kZero;
  Note note = Note::kNone;
  bool planned_command = false;  // a command computed by the planner (following, rotating, waiting): ~cmd_latency
  GoalState state = GoalState::kActive;  // kSucceeded / kAborted end the goal (reason)
  std::string reason;
};

class NavigationSupervisor
{
public:
  //! @throws std::invalid_argument (params.validate()).
  explicit NavigationSupervisor(const SupervisorParams& params);

  //! A goal was accepted (the first, or one replacing the active goal): every patience restarts.
  void start(double now);
  //! Cancelled without a replacement.
  void preempt();
  //! The goal ends for a reason outside the cycle (a replacement goal was refused, shutdown).
  void abort(const std::string& reason);

  GoalState state() const { return state_; }
  const std::string& reason() const { return reason_; }
  //! No control cycle ran yet for this goal (the planner then takes it as a new goal, not a moved one).
  bool firstCycle() const { return first_cycle_; }
  //! The last planning attempt failed while people block the goal or the route.
  bool waitingForPeople() const { return waiting_for_people_; }
  //! Driving to the make-room point (the glue then controls towards it instead of the goal).
  bool makingRoom() const { return making_room_; }
  //! The glue found a make-room point after a PlanDecision::make_room and drives there.
  void beginMakingRoom(double now);
  //! ... or found none: look again after another make_room_after s of waiting.
  void makeRoomUnavailable(double now);
  //! Longest drive to a make-room point before waiting again. s.
  static constexpr double kMakeRoomTimeout = 10.0;

  //! Plan now? Without a plan always; with one at planner_frequency. (The glue also replans when the
  //! followed plan is blocked.)
  bool planDue(double now, bool have_plan) const;
  //! The result of a planning attempt at `now`: `planned` (a plan is followed), else `people_block`
  //! (a tracked person on the goal or people across the route, described by `who`) or a plain failure
  //! (`reason` from the planner).
  PlanDecision onPlanAttempt(double now, bool planned, bool people_block, const std::string& who,
                             const std::string& reason);
  //! One control cycle: `stale` (non-empty: a watchdog reason) stops the robot; without a plan it
  //! stands (a valid command while waiting for people); otherwise, or while making room, `control` runs
  //! the planner once. While making room, reaching the point (kGoalReached), finding nothing drivable or
  //! kMakeRoomTimeout end it: the robot stands and waits (a valid command), the goal goes on.
  CycleDecision onCycle(double now, const std::string& stale, bool have_plan,
                        const std::function<PlanResult()>& control);

private:
  SupervisorParams params_;
  GoalState state_ = GoalState::kIdle;
  std::string reason_;
  bool first_cycle_ = true;
  bool waiting_for_people_ = false;
  double last_plan_try_ = 0.0;  // s, last planning attempt (kept across goals, as the navigator's)
  double last_plan_ok_ = 0.0;  // s, last plan (or end of a people wait): planner_patience
  double people_wait_since_ = 0.0;  // s, start of the current people wait
  bool making_room_ = false;
  double make_room_since_ = 0.0;  // s, start of the current make-room drive
  double make_room_mark_ = 0.0;  // s, make_room_after counts from here (wait start, end of the last drive)
  double last_valid_cmd_ = 0.0;  // s, last valid command: controller_patience
};

}  // namespace core
}  // namespace dwa_social
