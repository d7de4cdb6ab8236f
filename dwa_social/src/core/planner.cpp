#include "dwa_social/core/planner.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

#include "dwa_social/core/admissible_velocities.h"
#include "dwa_social/core/critic_factory.h"
#include "dwa_social/core/dynamic_window.h"
#include "dwa_social/core/evasion.h"
#include "dwa_social/core/social_speed_limit.h"
#include "dwa_social/core/velocity_samples.h"
#include "social_layer/core/cost_values.h"

namespace dwa_social
{
namespace core
{
namespace costs = social_layer::costs;

const char* toString(PlanStatus status)
{
  switch (status)
  {
    case PlanStatus::kFollowing:
      return "following";
    case PlanStatus::kRotatingToGoal:
      return "rotating_to_goal";
    case PlanStatus::kGoalReached:
      return "goal_reached";
    case PlanStatus::kNoAdmissibleTrajectory:
      return "no_admissible_trajectory";
    case PlanStatus::kWaitingForPeople:
      return "waiting_for_people";
    case PlanStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

namespace
{
//! m/s, below this measured speed the angular-jerk window is not applied.
constexpr double kJerkMinSpeed = 0.1;
//! m, an evasive trajectory must keep at least this much more predicted distance than the command it replaces.
constexpr double kEvasionGain = 0.05;
//! m/s, the slowest reversing sample of the evasion (slower is standing still, which it is compared with).
constexpr double kReverseMinSpeed = 0.02;
// m beyond contact (robot circumscribed radius + body radius): a forward trajectory whose collision pose
// is this near a tracked person ran into that person, not into a corner (back_up.h).
constexpr double kBackUpPersonMargin = 0.2;

bool finitePose(const Pose2& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

// n evenly spaced samples over [lo, hi] (one sample: hi, the fastest).
double sample(const Interval& in, int n, int k)
{
  if (n <= 1 || in.max <= in.min)
    return in.max;
  return in.min + (in.max - in.min) * static_cast<double>(k) / static_cast<double>(n - 1);
}

const char* collisionReason(std::uint8_t cost)
{
  if (cost == costs::LETHAL_OBSTACLE)
    return "footprint touches a lethal cell (254) at this distance along the trajectory (m)";
  if (cost == costs::INSCRIBED_INFLATED_OBSTACLE)
    return "robot centre on an inscribed-inflated cell (253) at this distance along the trajectory (m)";
  return "footprint reaches unknown space or leaves the costmap at this distance along the trajectory (m)";
}

PlanResult zeroResult(PlanStatus status, std::string reason)
{
  PlanResult r;
  r.status = status;
  r.reason = std::move(reason);
  return r;
}
}  // namespace

Planner::Planner(const PlannerParams& params) : params_(params), stall_(params.stall), back_up_(params.back_up)
{
  params_.validate();
  buildCritics();
  view_.setOptions(params_.unknown_is_lethal, params_.clearance_max);
  view_.setCountWallHalo(params_.social_count_wall_halo);
}

void Planner::buildCritics()
{
  scorer_ = Scorer();
  for (const std::string& name : params_.critics)
    scorer_.addCritic(makeCritic(name, params_));
}

void Planner::setParams(const PlannerParams& params)
{
  params.validate();
  params_ = params;
  // Critics keep their memory (oscillation) across a live retune; only their settings change. A
  // different critic list builds a new set.
  bool same_list = scorer_.size() == params_.critics.size();
  for (std::size_t c = 0; same_list && c < scorer_.size(); ++c)
    same_list = scorer_.critic(c).name() == params_.critics[c];
  if (same_list)
    for (std::size_t c = 0; c < scorer_.size(); ++c)
      configureCritic(scorer_.critic(c), params_);
  else
    buildCritics();
  view_.setOptions(params_.unknown_is_lethal, params_.clearance_max);
  view_.setCountWallHalo(params_.social_count_wall_halo);
  stall_.setParams(params_.stall);
  const BackUpParams& b = back_up_.params();
  if (b.after != params_.back_up.after || b.distance != params_.back_up.distance || b.speed != params_.back_up.speed ||
      b.max_per_goal != params_.back_up.max_per_goal)
    back_up_.setParams(params_.back_up);  // (a back-up under way ends; an unrelated retune keeps it)
  applySocialScale(social_scale_);
}

void Planner::applySocialScale(double scale)
{
  social_scale_ = scale;
  for (const char* name : { "social", "predicted_social", "passing" })
    if (Critic* critic = scorer_.find(name))  // a critic list may leave one out
      critic->setWeight(criticScale(name, params_) * scale);
}

PeopleInput Planner::setPeople(const std::vector<PredictedPerson>& people)
{
  PeopleInput in;
  people_.clear();
  for (const PredictedPerson& p : people)
  {
    if (!p.state.finite() || !std::isfinite(p.age))
    {
      ++in.skipped_non_finite;
      continue;
    }
    if (std::hypot(p.state.vx, p.state.vy) > params_.prediction.max_person_speed)
    {
      ++in.skipped_too_fast;
      continue;
    }
    people_.push_back(PredictedPerson{ p.state, std::max(0.0, p.age) });
  }
  in.accepted = people_.size();
  return in;
}

void Planner::setGoal(const Pose2& goal)
{
  goal_ = goal;
  has_goal_ = finitePose(goal);
  xy_latched_ = false;
  scorer_.reset();
  rememberCommand(false, 0.0);
  stall_.reset();
  back_up_.reset();
  back_up_refusal_.clear();
  log_notes_.clear();
  evading_ = false;
  applySocialScale(1.0);
}

void Planner::moveGoal(const Pose2& goal)
{
  if (finitePose(goal))
    goal_ = goal;
}

bool Planner::isGoalReached(const Pose2& robot) const
{
  if (!has_goal_)
    return false;
  const bool xy = xy_latched_ || std::hypot(goal_.x - robot.x, goal_.y - robot.y) <= params_.goal.xy_goal_tolerance;
  return xy && std::fabs(std::remainder(goal_.theta - robot.theta, 2.0 * M_PI)) <= params_.goal.yaw_goal_tolerance;
}

double Planner::distanceToCollision(const Trajectory& traj, const FootprintStats& stats) const
{
  if (stats.collision)
    return stats.collision_distance;
  // The robot runs (v, w) for one control period and then brakes along the same arc: the arc must be
  // free for that distance. When the horizon is shorter, look past it.
  const double speed = std::fabs(traj.v);
  const double needed = speed * params_.control_period + stoppingDistance(speed, params_.limits.decel_lim_x);
  const double simulated = traj.arcLength(traj.poses.size() - 1);
  if (speed <= 0.0 || needed <= simulated || traj.dt <= 0.0)
    return std::numeric_limits<double>::infinity();
  Pose2 p = traj.poses.back();
  const double step = speed * traj.dt;
  for (double s = simulated + step; s < needed + step; s += step)
  {
    p = extendPose(p, traj.v, traj.w, traj.dt, 1);
    if (view_.isColliding(p))
      return s;
  }
  return std::numeric_limits<double>::infinity();
}

PlanResult Planner::rotateToGoal(const Pose2& robot, double v, double w)
{
  const double err = std::remainder(goal_.theta - robot.theta, 2.0 * M_PI);
  const KinematicLimits& lim = params_.limits;
  // Proportional turn, slow enough to stop at the goal yaw, inside V_s and V_d.
  double w_cmd = params_.goal.rotate_gain * err;
  const double w_stop = std::sqrt(2.0 * lim.decel_lim_theta * std::fabs(err));
  w_cmd = std::max(-w_stop, std::min(w_stop, w_cmd));
  const VelocityWindow win = dynamicWindow(lim, v, w, params_.control_period);
  w_cmd = std::max(win.w.min, std::min(win.w.max, w_cmd));
  // Stop translating as fast as the window allows.
  const double v_cmd = std::max(win.v.min, std::min(win.v.max, 0.0));
  candidates_.resize(std::max<std::size_t>(candidates_.size(), 1));
  stats_.resize(std::max<std::size_t>(stats_.size(), 1));
  rollout(robot, v_cmd, w_cmd, params_.rollout, candidates_[0]);
  view_.evaluate(candidates_[0], stats_[0]);
  candidate_count_ = 1;
  table_.reset(1, scorer_.size());
  if (stats_[0].collision)
  {
    table_.reject(0, Rejection{ "footprint", collisionReason(stats_[0].collision_cost), stats_[0].collision_distance });
    return zeroResult(PlanStatus::kNoAdmissibleTrajectory,
                      "rotating in place to the goal yaw is blocked: " + table_.rejection(0).describe());
  }
  table_.best_ = 0;
  table_.total_[0] = 0.0;
  PlanResult r;
  r.status = PlanStatus::kRotatingToGoal;
  r.v = v_cmd;
  r.w = w_cmd;
  r.best = 0;
  return r;
}

bool Planner::blockedByPeople(const Pose2& robot) const
{
  if (params_.yield_distance <= 0.0)
    return false;
  for (std::size_t i = 0; i < candidate_count_; ++i)
    if (std::string(table_.rejection(i).critic) == "predicted_social")
      return true;
  for (const PredictedPerson& p : people_)
  {
    const social_layer::core::PersonState now = extrapolate(p.state, p.age);
    if (std::hypot(now.x - robot.x, now.y - robot.y) <= params_.yield_distance)
      return true;
  }
  return false;
}

std::map<std::string, std::size_t> Planner::rejectionsByCritic(double min_speed) const
{
  std::map<std::string, std::size_t> by_critic;
  const std::size_t n = std::min(candidate_count_, table_.candidates());
  for (std::size_t i = 0; i < n; ++i)
    if (table_.rejected(i) && std::fabs(candidates_[i].v) >= min_speed)
      ++by_critic[table_.rejection(i).critic];
  return by_critic;
}

std::string Planner::summariseRejections() const
{
  std::ostringstream s;
  s << "all " << candidate_count_ << " trajectories rejected:";
  for (const auto& kv : rejectionsByCritic(0.0))
    s << " " << kv.first << " x" << kv.second;
  if (candidate_count_ > 0)
    s << "; e.g. " << table_.rejection(candidate_count_ / 2).describe();
  return s.str();
}

std::string Planner::describeStandstill(double moving_speed) const
{
  const std::map<std::string, std::size_t> by_critic = rejectionsByCritic(moving_speed);
  std::size_t moving = 0, rejected = 0;
  int best_moving = -1;
  const std::size_t n = std::min(candidate_count_, table_.candidates());
  for (std::size_t i = 0; i < n; ++i)
  {
    if (std::fabs(candidates_[i].v) < moving_speed)
      continue;
    ++moving;
    if (table_.rejected(i))
      ++rejected;
    else if (best_moving < 0 || table_.total(i) > table_.total(static_cast<std::size_t>(best_moving)))
      best_moving = static_cast<int>(i);
  }
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << "moving: " << rejected << " of " << moving << " rejected";
  if (!by_critic.empty())
  {
    s << " (";
    bool first = true;
    for (const auto& kv : by_critic)
    {
      s << (first ? "" : ", ") << kv.first << " x" << kv.second;
      first = false;
    }
    s << ")";
  }
  // "v 0.10 w 0.00 G 0.13 (heading +0.45 velocity +0.20 social -0.30)": the non-zero contributions
  const auto candidate = [&](std::size_t i) {
    s << "v " << candidates_[i].v << " w " << candidates_[i].w << " G " << table_.total(i) << " (";
    bool first = true;
    for (std::size_t c = 0; c < scorer_.size() && c < table_.critics(); ++c)
    {
      const double x = table_.contribution(i, c);
      if (std::fabs(x) < 0.005)
        continue;
      s << (first ? "" : " ") << scorer_.critic(c).name() << (x >= 0.0 ? " +" : " ") << x;
      first = false;
    }
    s << ")";
  };
  if (best_moving >= 0)
  {
    s << "; best moving ";
    candidate(static_cast<std::size_t>(best_moving));
    if (table_.best() >= 0 && table_.best() != best_moving)
    {
      s << " < best ";
      candidate(static_cast<std::size_t>(table_.best()));
    }
  }
  return s.str();
}

PlanResult Planner::computeVelocityCommands(const Pose2& robot, double v, double w,
                                            const social_layer::core::GridView& grid)
{
  if (stall_.scale() != social_scale_)  // the weights change only when the relaxation steps
    applySocialScale(stall_.scale());
  PlanResult r = computeCommand(robot, v, w, grid);
  if (r.status != PlanStatus::kInvalidInput)
  {
    r = backUpIfCornered(robot, v, w, r);
    // progress is measured along the global plan (a loop among walkers does not shorten it; a way
    // around a wall that first leads away from the goal is not a lack of progress)
    const double left = params_.stall.progress_time > 0.0 ?
                            lengthLeft(plan_, nearestVertex(plan_, robot.x, robot.y), robot.x, robot.y,
                                       social_layer::core::Point2{ goal_.x, goal_.y }) :
                            std::numeric_limits<double>::quiet_NaN();
    const double before = stall_.scale();
    stall_.update(params_.control_period, r.status == PlanStatus::kFollowing, r.v, robot, left);
    if (stall_.scale() != before)
    {
      std::ostringstream note;
      note << "stall relaxation: social weights x" << stall_.scale() << " (were x" << before << ")";
      if (stall_.scale() < before)
        note << ", the robot stood while following its plan"
             << (stall_.progressSteps() > 0 ? " or made no progress along it" : "");
      else
        note << ", the robot moved on";
      log_notes_.push_back(note.str());
    }
  }
  return r;
}

std::vector<std::string> Planner::takeLogNotes()
{
  std::vector<std::string> notes;
  notes.swap(log_notes_);
  return notes;
}

bool Planner::cornered(const PlanResult& r) const
{
  const double moving = params_.stall.stall_speed;
  if (r.status == PlanStatus::kFollowing)
  {
    if (!r.reason.empty() || std::fabs(r.v) >= moving)  // driving, or evading a person
      return false;
  }
  else if (r.status != PlanStatus::kNoAdmissibleTrajectory)
    return false;
  const double near_person = view_.footprint().circumscribed_radius +
                             params_.prediction.personal_space.body_radius + kBackUpPersonMargin;
  std::size_t forward = 0;
  const std::size_t n = std::min(candidate_count_, table_.candidates());
  for (std::size_t i = 0; i < n; ++i)
  {
    const Trajectory& t = candidates_[i];
    if (t.v < moving)
      continue;
    ++forward;
    if (!table_.rejected(i))
      return false;
    const std::string critic = table_.rejection(i).critic;
    if (critic != "footprint" && critic != "admissible_velocities")
      return false;
    const FootprintStats& s = stats_[i];
    if (!s.collision || s.collision_index >= t.poses.size())
      return false;
    const Pose2& hit = t.poses[s.collision_index];
    for (const PredictedPerson& p : people_)
    {
      const social_layer::core::PersonState now = extrapolate(p.state, p.age);
      if (std::hypot(hit.x - now.x, hit.y - now.y) <= near_person)
        return false;  // the way is blocked by a person: wait or evade, do not back away
    }
  }
  return forward > 0;
}

PlanResult Planner::backUpIfCornered(const Pose2& robot, double v, double w, const PlanResult& r)
{
  if (params_.back_up.after <= 0.0)
    return r;  // off (the default)
  if (r.status == PlanStatus::kGoalReached || r.status == PlanStatus::kRotatingToGoal)
  {
    back_up_.stop();
    return r;
  }
  const bool was_active = back_up_.active();
  const bool is_cornered = !was_active && cornered(r);
  const double cornered_for = back_up_.corneredFor() + (is_cornered ? params_.control_period : 0.0);
  if (!back_up_.update(params_.control_period, is_cornered, robot))
    return r;
  // Straight back (w as near 0 as V_d allows), as fast as V_d allows up to back_up_speed.
  KinematicLimits limits = params_.limits;
  limits.min_vel_x = std::min(limits.min_vel_x, -params_.back_up.speed);
  const VelocityWindow win = dynamicWindow(limits, v, w, params_.control_period);
  const double vb = std::max(-params_.back_up.speed, win.v.min);
  const double wb = std::min(std::max(0.0, win.w.min), win.w.max);
  if (vb > -kReverseMinSpeed)
    return r;  // still braking from driving forward: back up from the next cycle on
  const std::size_t k = candidate_count_;  // after the window's candidates (evasion's reversing ones are stale)
  if (candidates_.size() <= k)
  {
    candidates_.resize(k + 1);
    stats_.resize(k + 1);
  }
  Rejection why;
  std::ostringstream refused;
  if (!checkedRollout(robot, vb, wb, limits, candidates_[k], stats_[k], why))
    refused << "backing up refused: " << why.describe();
  else if (!people_.empty())
  {
    const double reach = params_.prediction.tooCloseDistance(view_.footprint().circumscribed_radius);
    const double d = minPredictedDistance(candidates_[k], people_, params_.prediction.horizon,
                                          params_.evasion_look_ahead, params_.evasion_time_step);
    if (d <= reach)
      refused << "backing up refused: a person is predicted within " << d << " m of the robot";
  }
  if (!refused.str().empty())
  {
    back_up_.stop();
    back_up_refusal_ = refused.str();
    log_notes_.push_back(back_up_refusal_);
    return r;
  }
  PlanResult b;
  b.status = PlanStatus::kFollowing;
  b.v = vb;
  b.w = wb;
  b.best = static_cast<int>(k);
  std::ostringstream reason;
  reason << "backing up (" << back_up_.count() << " of " << params_.back_up.max_per_goal << " for this goal, "
         << back_up_.travelled() << " of " << params_.back_up.distance << " m)";
  if (!was_active)
  {
    reason << ": every forward trajectory ran into an obstacle for " << cornered_for << " s (";
    const char* sep = "";
    for (const auto& kv : rejectionsByCritic(params_.stall.stall_speed))
    {
      reason << sep << kv.first << " x" << kv.second;
      sep = ", ";
    }
    reason << ")";
  }
  b.reason = reason.str();
  if (!was_active)
    log_notes_.push_back(b.reason);
  rememberCommand(false, 0.0);  // not a planned sample: no jerk memory
  return b;
}

void Planner::endEvasion(const char* note)
{
  if (evading_)
    log_notes_.push_back(note);
  evading_ = false;
}

PlanResult Planner::computeCommand(const Pose2& robot, double v, double w, const social_layer::core::GridView& grid)
{
  candidate_count_ = 0;
  table_.reset(0, scorer_.size());
  if (!has_goal_)
    return zeroResult(PlanStatus::kInvalidInput, "no goal");
  if (!finitePose(robot) || !std::isfinite(v) || !std::isfinite(w))
    return zeroResult(PlanStatus::kInvalidInput, "robot pose or velocity is not finite");
  if (grid.data == nullptr || grid.size_x == 0 || grid.size_y == 0)
    return zeroResult(PlanStatus::kInvalidInput, "empty costmap");
  view_.update(grid);
  view_.setSocialFloor(0);

  const double d_goal = std::hypot(goal_.x - robot.x, goal_.y - robot.y);
  const bool within_xy = d_goal <= params_.goal.xy_goal_tolerance;
  if (within_xy && params_.goal.latch_xy_goal_tolerance)
    xy_latched_ = true;
  if (within_xy || xy_latched_)
  {
    endEvasion("evasion over: the robot is at the goal");
    if (std::fabs(std::remainder(goal_.theta - robot.theta, 2.0 * M_PI)) <= params_.goal.yaw_goal_tolerance)
      return zeroResult(PlanStatus::kGoalReached, "");
    rememberCommand(false, 0.0);  // rotating in place is not a planned sample: no jerk memory
    PlanResult r = rotateToGoal(robot, v, w);
    if (r.status == PlanStatus::kRotatingToGoal)
      scorer_.onCommand(robot, r.v, r.w);
    return r;
  }

  // V_s near people: the forward limit falls with the distance to the nearest person ahead.
  KinematicLimits limits = params_.limits;
  const double contact = view_.footprint().circumscribed_radius + params_.prediction.personal_space.body_radius;
  limits.max_vel_x = core::socialSpeedLimit(robot, people_, contact, limits.max_vel_x, params_.social_speed);
  limits.max_vel_x = std::max(limits.max_vel_x, limits.min_vel_x);  // V_s stays non-empty
  social_speed_limit_ = limits.max_vel_x;
  const VelocityWindow full = dynamicWindow(limits, v, w, params_.control_period);
  CriticContext ctx;
  ctx.robot = robot;
  ctx.v = v;
  ctx.w = w;
  ctx.plan = &plan_;
  ctx.plan_nearest = nearestVertex(plan_, robot.x, robot.y);
  ctx.goal = goal_;
  ctx.view = &view_;
  ctx.limits = &params_.limits;
  ctx.people = &people_;
  // The goal's own social cost (the user chose it, perhaps inside someone's personal space) is the floor of
  // the social term (CostmapView::setSocialFloor; predicted_social does the same per person).
  const PoseCost at_goal = view_.poseCost(goal_);
  if (!at_goal.colliding())
    view_.setSocialFloor(at_goal.social);
  scorer_.prepare(ctx);

  // A smoother command within V_d: the angular-jerk window of the last commands, unless it leaves
  // nothing admissible (then this cycle samples all of V).
  VelocityWindow win = full;
  bool jerk_limited = false;
  // Not from (near) standstill: there the window would be a fixed point (no turn, so no acceleration to
  // continue, so no turn) in which a stopped robot facing away from its route stays forever.
  if (params_.jerk_lim_theta > 0.0 && have_last_cmd_ && std::fabs(v) >= kJerkMinSpeed)
  {
    const Interval jw = full.w.intersect(angularJerkWindow(last_w_, last_alpha_, params_.jerk_lim_theta,
                                                           params_.control_period));
    if (!jw.empty())
    {
      win.w = jw;
      jerk_limited = true;
    }
  }
  // "Keep turning as commanded" and "straight" are samples of the window (velocity_samples.h); not inside
  // the jerk window, whose fine grid is centred on continuing the last angular acceleration instead.
  hold_w_ = have_last_cmd_ ? last_w_ : w;
  snap_samples_ = !jerk_limited;
  int best = evaluateWindow(robot, win);
  jerk_window_dropped_ = false;
  if (best < 0 && jerk_limited)
  {
    jerk_window_dropped_ = true;
    snap_samples_ = true;
    best = evaluateWindow(robot, full);
  }
  double kept = 0.0;
  const int evasive = evasiveCandidate(robot, v, w, best, kept);
  if (evasive >= 0)
  {
    PlanResult r;
    r.status = PlanStatus::kFollowing;
    r.v = candidates_[static_cast<std::size_t>(evasive)].v;
    r.w = candidates_[static_cast<std::size_t>(evasive)].w;
    r.best = evasive;
    std::ostringstream why;
    why << (r.v < 0.0 ? "evading backwards" : "evading") << ": a person is predicted to come within " << kept
        << " m of the robot otherwise";
    r.reason = why.str();
    if (!evading_)
      log_notes_.push_back(r.reason);
    evading_ = true;
    scorer_.onCommand(robot, r.v, r.w);
    rememberCommand(true, r.w);
    return r;
  }
  endEvasion("evasion over: no person is predicted to come too near with the normal command");
  if (best < 0)
  {
    rememberCommand(false, 0.0);
    if (!blockedByPeople(robot))
      return zeroResult(PlanStatus::kNoAdmissibleTrajectory, summariseRejections());
    // Stopping is always allowed: the robot waits for the person to pass (the command memory sees the stop).
    scorer_.onCommand(robot, 0.0, 0.0);
    return zeroResult(PlanStatus::kWaitingForPeople, "waiting for a person to clear the way: " + summariseRejections());
  }
  PlanResult r;
  r.status = PlanStatus::kFollowing;
  r.v = candidates_[static_cast<std::size_t>(best)].v;
  r.w = candidates_[static_cast<std::size_t>(best)].w;
  r.best = best;
  scorer_.onCommand(robot, r.v, r.w);
  rememberCommand(true, r.w);
  return r;
}

int Planner::evasiveCandidate(const Pose2& robot, double v, double w, int best, double& kept_distance)
{
  if (!params_.evade_people || people_.empty() || params_.weights.predicted_social <= 0.0 || candidate_count_ == 0)
    return -1;
  const double horizon = params_.prediction.horizon;
  const double reach = params_.prediction.tooCloseDistance(view_.footprint().circumscribed_radius);
  const Trajectory& any = candidates_[0];
  // Past the rollout, each trajectory going on straight (evasion.h; 0 = the rollout only).
  const double look_ahead = params_.evasion_look_ahead;
  kept_distance = best >= 0 ? minPredictedDistance(candidates_[static_cast<std::size_t>(best)], people_, horizon,
                                                   look_ahead, params_.evasion_time_step)
                            : minPredictedDistanceStanding(robot, std::max(any.duration(), look_ahead), any.dt,
                                                           people_, horizon);
  // hysteresis: an evasion under way ends only with evasion_release_margin to spare
  const double release = evading_ ? reach + params_.evasion_release_margin : reach;
  if (kept_distance > release)
    return -1;  // nobody comes too near with the normal command
  int pick = -1;
  double pick_distance = kept_distance + kEvasionGain;
  for (std::size_t i = 0; i < candidate_count_; ++i)
  {
    // only trajectories nothing but the prediction or heading/max_angle refused (no obstacle, admissible,
    // no oscillation): getting out of a walker's way may take a turn that a loop guard refuses otherwise
    if (table_.rejected(i) && std::strcmp(table_.rejection(i).critic, "predicted_social") != 0 &&
        std::strcmp(table_.rejection(i).critic, "heading") != 0)
      continue;
    const double d = minPredictedDistance(candidates_[i], people_, horizon, look_ahead, params_.evasion_time_step);
    if (d > pick_distance)
    {
      pick_distance = d;
      pick = static_cast<int>(i);
    }
  }
  const int back = reverseEvasion(robot, v, w, pick_distance);
  return back >= 0 ? back : pick;
}

int Planner::reverseEvasion(const Pose2& robot, double v, double w, double& pick_distance)
{
  // With min_vel_x < 0 the window itself samples reversing, and the evasion has judged those already.
  if (params_.evasion_reverse_speed <= 0.0 || params_.limits.min_vel_x < 0.0)
    return -1;
  KinematicLimits limits = params_.limits;
  limits.min_vel_x = -params_.evasion_reverse_speed;
  VelocityWindow win = dynamicWindow(limits, v, w, params_.control_period);
  // Only the reversing part: the forward part was sampled already (and is all from a robot driving on).
  win.v.max = std::min(win.v.max, -kReverseMinSpeed);
  if (win.empty())
    return -1;
  const int nv = std::max(2, params_.vx_samples / 2), nw = params_.vth_samples;
  const std::size_t first = candidate_count_;
  const std::size_t n = first + static_cast<std::size_t>(nv) * static_cast<std::size_t>(nw);
  if (candidates_.size() < n)
  {
    candidates_.resize(n);
    stats_.resize(n);
  }
  const double horizon = params_.prediction.horizon;
  int pick = -1;
  std::size_t i = first;
  for (int a = 0; a < nv; ++a)
  {
    const double vs = sample(win.v, nv, a);
    for (int b = 0; b < nw; ++b, ++i)
    {
      Rejection why;
      if (!checkedRollout(robot, vs, sample(win.w, nw, b), limits, candidates_[i], stats_[i], why))
        continue;
      const double d = minPredictedDistance(candidates_[i], people_, horizon, params_.evasion_look_ahead,
                                            params_.evasion_time_step);
      if (d > pick_distance)
      {
        pick_distance = d;
        pick = static_cast<int>(i);
      }
    }
  }
  return pick;
}

bool Planner::checkedRollout(const Pose2& robot, double v, double w, const KinematicLimits& limits, Trajectory& traj,
                             FootprintStats& stats, Rejection& why) const
{
  rollout(robot, v, w, params_.rollout, traj);
  view_.evaluate(traj, stats);
  if (stats.collision)
  {
    why = Rejection{ "footprint", collisionReason(stats.collision_cost), stats.collision_distance };
    return false;
  }
  // V_a: the command runs for a control period before the next cycle can brake, so the free distance
  // left for braking is the distance to the collision minus |v| x control_period.
  double free_distance = distanceToCollision(traj, stats);
  if (std::isfinite(free_distance))
    free_distance -= std::fabs(v) * params_.control_period;
  const Admissibility adm = checkAdmissible(v, w, free_distance, limits);
  if (!adm.admissible)
  {
    why = Rejection{ "admissible_velocities", adm.reason, adm.max_v };
    return false;
  }
  return true;
}

int Planner::evaluateWindow(const Pose2& robot, const VelocityWindow& win)
{
  const int nv = params_.vx_samples, nw = params_.vth_samples;
  const std::size_t n = static_cast<std::size_t>(nv) * static_cast<std::size_t>(nw);
  if (candidates_.size() < n)
  {
    candidates_.resize(n);
    stats_.resize(n);
  }
  candidate_count_ = n;
  table_.reset(n, scorer_.size());
  turnRateSamples(win.w, nw, snap_samples_ ? hold_w_ : std::numeric_limits<double>::quiet_NaN(), w_samples_,
                  snap_samples_);
  std::size_t i = 0;
  for (int a = 0; a < nv; ++a)
  {
    const double vs = sample(win.v, nv, a);
    for (int b = 0; b < nw; ++b, ++i)
    {
      const double ws = w_samples_[static_cast<std::size_t>(b)];
      Rejection why;
      if (!checkedRollout(robot, vs, ws, params_.limits, candidates_[i], stats_[i], why))
      {
        table_.reject(i, why);
        continue;
      }
      scorer_.scoreCandidate(i, candidates_[i], stats_[i], table_);
    }
  }
  scorer_.finalise(table_);
  // Command hysteresis: keep the last turn rate unless something else scores clearly higher.
  const int best = table_.best();
  if (params_.command_hysteresis > 0.0 && best >= 0 && snap_samples_ && have_last_cmd_)
  {
    int hold = -1;
    for (std::size_t k = 0; k < n; ++k)
      if (!table_.rejected(k) && candidates_[k].w == hold_w_ &&
          (hold < 0 || table_.total(k) > table_.total(static_cast<std::size_t>(hold))))
        hold = static_cast<int>(k);
    if (hold >= 0 && table_.total(static_cast<std::size_t>(hold)) >=
                         table_.total(static_cast<std::size_t>(best)) - params_.command_hysteresis)
      table_.best_ = hold;
  }
  return table_.best();
}

void Planner::rememberCommand(bool following, double w)
{
  if (!following)
  {
    have_last_cmd_ = false;
    last_w_ = 0.0;
    last_alpha_ = 0.0;
    return;
  }
  last_alpha_ = have_last_cmd_ ? (w - last_w_) / params_.control_period : 0.0;
  last_w_ = w;
  have_last_cmd_ = true;
}

}  // namespace core
}  // namespace dwa_social
