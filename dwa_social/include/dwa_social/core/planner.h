// The Dynamic Window Approach (Fox et al. 1997) on a layered costmap: sample vx_samples x vth_samples
// in V = V_s ∩ V_d, roll each out, reject footprint collisions (253/254) and velocities outside V_a,
// score the rest with the critics and command the best. Goal handling: xy tolerance (optionally
// latched), then rotate in place to the goal yaw. Every outcome is a result with a status and reason.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dwa_social/core/back_up.h"
#include "dwa_social/core/costmap_view.h"
#include "dwa_social/core/dynamic_window.h"
#include "dwa_social/core/global_path.h"
#include "dwa_social/core/planner_params.h"
#include "dwa_social/core/scorer.h"

namespace dwa_social
{
namespace core
{
enum class PlanStatus
{
  kFollowing,  // driving the best trajectory
  kRotatingToGoal,  // within xy tolerance, turning to the goal yaw
  kGoalReached,  // zero command, goal reached
  kNoAdmissibleTrajectory,  // zero command: every candidate rejected (reason says why)
  kWaitingForPeople,  // zero command: every candidate rejected, a person blocks the way; wait, do not fail
  kInvalidInput,  // zero command: NaN pose/velocity, no goal, ...
};
const char* toString(PlanStatus status);

struct PlanResult
{
  PlanStatus status = PlanStatus::kInvalidInput;
  double v = 0.0;  // m/s, command
  double w = 0.0;  // rad/s, command
  std::string reason;  // empty when following normally
  int best = -1;  // index into candidates() of the chosen trajectory (-1: none)
  bool zero() const { return v == 0.0 && w == 0.0; }
};

class Planner
{
public:
  //! @throws std::invalid_argument (params.validate()).
  explicit Planner(const PlannerParams& params);

  //! Live change (dynamic_reconfigure). @throws std::invalid_argument, keeping the old parameters.
  void setParams(const PlannerParams& params);
  const PlannerParams& params() const { return params_; }
  void setFootprint(const social_layer::core::Footprint& footprint) { view_.setFootprint(footprint); }
  //! The local costmap's inflation (CostmapView::setInflation): its wall halos under the footprint are
  //! not social cost. Without it every cost below 253 under the footprint is.
  void setInflation(const InflationModel& inflation) { view_.setInflation(inflation); }

  //! A new goal (local costmap frame): clears the latched xy and the oscillation memory.
  void setGoal(const Pose2& goal);
  //! The same goal seen in a frame that drifted (e.g. re-expressed in odom each cycle): keeps the latch
  //! and the oscillation memory.
  void moveGoal(const Pose2& goal);
  //! Forget the goal (the next cycle reports kInvalidInput until setGoal).
  void clearGoal() { has_goal_ = false; }
  bool hasGoal() const { return has_goal_; }
  const Pose2& goal() const { return goal_; }
  //! The global plan in the local costmap frame (may be empty: then the heading aims at the goal).
  void setPlan(const Path2& plan) { plan_ = plan; }
  const Path2& plan() const { return plan_; }

  //! Tracked people for the next cycles (local costmap frame; age = seconds from each measurement to the
  //! next computeVelocityCommands, negative ages are clamped to 0). Non-finite entries are skipped and
  //! counted. An empty vector: nobody (the predictive critic scores 0). The caller refreshes the ages
  //! every cycle.
  PeopleInput setPeople(const std::vector<PredictedPerson>& people);
  const std::vector<PredictedPerson>& people() const { return people_; }

  //! One control cycle. `grid` must stay valid during the call only.
  PlanResult computeVelocityCommands(const Pose2& robot, double v, double w, const social_layer::core::GridView& grid);

  //! Within xy and yaw tolerance of the goal?
  bool isGoalReached(const Pose2& robot) const;

  // Last cycle's candidates and scores (visualisation, tests).
  const std::vector<Trajectory>& candidates() const { return candidates_; }
  std::size_t candidateCount() const { return candidate_count_; }
  const ScoreTable& table() const { return table_; }
  const Scorer& scorer() const { return scorer_; }
  const CostmapView& view() const { return view_; }
  //! Did the last cycle have to drop the angular-jerk window (nothing admissible inside it)?
  bool jerkWindowDropped() const { return jerk_window_dropped_; }
  //! m/s, the forward limit of V_s in the last cycle that formed a window (max_vel_x unless people ahead
  //! lowered it; 0 before the first).
  double socialSpeedLimit() const { return social_speed_limit_; }
  //! Let the stall relaxation scale the social critics (default), or not (e.g. a person on the goal).
  void allowStallRelaxation(bool allowed) { stall_.allow(allowed); }
  //! Scale the social critics' weights had in the last cycle (1 = not relaxed).
  double socialScale() const { return social_scale_; }
  //! Why the last cycle did not drive (for a log line when the robot stands while following): how many of
  //! the moving candidates (|v| >= `moving_speed` m/s) were rejected, by critic, and the best admissible
  //! moving one against the best, each with its critics' non-zero contributions to G. E.g. "moving: 9 of
  //! 60 rejected (footprint x9); best moving v 0.10 w 0.00 G 0.13 (heading +0.45 velocity +0.20 social
  //! -0.52) < best v 0.00 w 0.00 G 0.22 (heading +0.50 ...)".
  std::string describeStandstill(double moving_speed = 0.05) const;
  //! Backing up out of a corner (back_up.h) in the last cycle; the result's reason says why.
  bool backingUp() const { return back_up_.active(); }
  const BackUp& backUp() const { return back_up_; }
  //! Why the last back-up that was due could not drive (something behind the robot); empty if none.
  const std::string& backUpRefusal() const { return back_up_refusal_; }
  //! Lines for the host's log (INFO), each once, since the last call: the stall relaxation changed the
  //! social weights' scale ("stall relaxation: social weights x0.5 (were x1), the robot stood ..."), a
  //! back-up began (its reason) or a due one was refused, an evasion of a predicted person began
  //! ("evading: a person is predicted to come within 0.42 m of the robot otherwise") or ended.
  std::vector<std::string> takeLogNotes();

private:
  //! The scorer's critics from params_.critics (critic_factory.h).
  void buildCritics();
  PlanResult rotateToGoal(const Pose2& robot, double v, double w);
  //! computeVelocityCommands without the stall relaxation's bookkeeping.
  PlanResult computeCommand(const Pose2& robot, double v, double w, const social_layer::core::GridView& grid);
  std::string summariseRejections() const;
  //! The normal command `r` stands (or nothing was admissible) and every forward candidate (v >= the
  //! stall relaxation's stall_speed) ran into an obstacle that is no tracked person's body (back_up.h).
  bool cornered(const PlanResult& r) const;
  //! The back-up recovery's turn after the normal command `r`: `r` itself, or backing up.
  PlanResult backUpIfCornered(const Pose2& robot, double v, double w, const PlanResult& r);
  //! The last cycle's rejected candidates with |v| >= `min_speed` (m/s; 0 = all), counted by critic.
  std::map<std::string, std::size_t> rejectionsByCritic(double min_speed) const;
  double distanceToCollision(const Trajectory& traj, const FootprintStats& stats) const;
  //! Every candidate was rejected: is a person what blocks the way (a predicted_social rejection, or a
  //! tracked person within yield_distance of the robot)?
  bool blockedByPeople(const Pose2& robot) const;
  //! Evasion (evasion.h): the candidate to take instead of `best` (-1: keep `best`) when what `best`
  //! (or standing still, best < 0) does lets a predicted person come within the rejection distance.
  //! Candidates past candidateCount() in candidates() are the reversing ones it rolled out.
  int evasiveCandidate(const Pose2& robot, double v, double w, int best, double& kept_distance);
  //! The last cycle evaded and this one does not: one log note saying why (nothing otherwise).
  void endEvasion(const char* note);
  //! The evasion's reversing candidates (evasion_reverse_speed > 0): the reversing part of V_d from (v, w),
  //! appended to candidates_ after candidate_count_; each must be free of the footprint and admissible.
  //! Returns the index of the one keeping the largest predicted distance above `pick_distance` (which it
  //! raises to that distance), or -1.
  int reverseEvasion(const Pose2& robot, double v, double w, double& pick_distance);
  //! Roll out (v, w) from `robot` into `traj` / `stats` and check it: the footprint against the costmap,
  //! then V_a (braking before the collision) under `limits`. False with `why` set when it fails.
  bool checkedRollout(const Pose2& robot, double v, double w, const KinematicLimits& limits, Trajectory& traj,
                      FootprintStats& stats, Rejection& why) const;
  //! Roll out, check and score every (v, w) sample of `win`; returns the best index (or -1).
  int evaluateWindow(const Pose2& robot, const VelocityWindow& win);
  //! Remember the command sent (the jerk window's memory); `following` false forgets it.
  void rememberCommand(bool following, double w);
  //! Weights of social, predicted_social and passing = configured x scale.
  void applySocialScale(double scale);

  PlannerParams params_;
  CostmapView view_;
  Scorer scorer_;
  Path2 plan_;
  std::vector<PredictedPerson> people_;
  Pose2 goal_;
  bool has_goal_ = false;
  bool xy_latched_ = false;
  std::vector<Trajectory> candidates_;
  std::vector<FootprintStats> stats_;
  std::size_t candidate_count_ = 0;
  ScoreTable table_;
  bool have_last_cmd_ = false;  // jerk memory: the last two commands were planned (kFollowing)
  double last_w_ = 0.0;  // rad/s, last commanded w
  double last_alpha_ = 0.0;  // rad/s^2, (last w - the one before) / control period
  double hold_w_ = 0.0;  // rad/s, the turn-rate sample kept exact this cycle (last command, or the measured w)
  bool snap_samples_ = true;  // anchor hold_w_ and 0 in the samples this cycle
  std::vector<double> w_samples_;  // rad/s, this cycle's turn-rate samples (velocity_samples.h)
  bool jerk_window_dropped_ = false;  // the last cycle fell back to the full V_d window
  double social_speed_limit_ = 0.0;  // m/s, V_s's forward limit in the last cycle
  StallRelaxation stall_;
  BackUp back_up_;
  std::string back_up_refusal_;
  std::vector<std::string> log_notes_;  // takeLogNotes()
  bool evading_ = false;  // the last cycle's command was an evasion (for the notes at its start and end)
  double social_scale_ = 1.0;
};

}  // namespace core
}  // namespace dwa_social
