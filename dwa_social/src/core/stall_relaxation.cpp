#include "dwa_social/core/stall_relaxation.h"

#include <algorithm>
#include <cmath>

#include "dwa_social/core/validation.h"

namespace dwa_social
{
namespace core
{
void StallRelaxationParams::validate() const
{
  requireParam(stall_time >= 0.0 && std::isfinite(stall_time), "stall_time", stall_time, ">= 0 (s, 0 = off)");
  requireParam(relax_factor > 0.0 && relax_factor < 1.0, "stall_relax_factor", relax_factor, "in (0, 1)");
  requireParam(min_scale > 0.0 && min_scale <= 1.0, "stall_min_scale", min_scale, "in (0, 1]");
  requireParam(resume_distance > 0.0 && std::isfinite(resume_distance), "stall_resume_distance", resume_distance,
               "> 0 (m)");
  requireParam(stall_speed > 0.0 && std::isfinite(stall_speed), "stall_speed", stall_speed, "> 0 (m/s)");
  requireParam(progress_time >= 0.0 && std::isfinite(progress_time), "stall_progress_time", progress_time,
               ">= 0 (s, 0 = off)");
  requireParam(progress_distance > 0.0 && std::isfinite(progress_distance), "stall_progress_distance", progress_distance,
               "> 0 (m)");
}

StallRelaxation::StallRelaxation(const StallRelaxationParams& params) : params_(params)
{
  params_.validate();
}

void StallRelaxation::setParams(const StallRelaxationParams& params)
{
  params.validate();
  params_ = params;
  if (params_.stall_time <= 0.0 && params_.progress_time <= 0.0)
    reset();
  recompute();
}

void StallRelaxation::reset()
{
  stalled_for_ = 0.0;
  standstill_scale_ = 1.0;
  progress_steps_ = 0;
  have_mark_ = false;
  since_mark_ = 0.0;
  scale_ = 1.0;
}

void StallRelaxation::recompute()
{
  scale_ = std::max(params_.min_scale,
                    std::min(1.0, standstill_scale_ * std::pow(params_.relax_factor, progress_steps_)));
}

void StallRelaxation::allow(bool allowed)
{
  allowed_ = allowed;
  if (!allowed)
    reset();
}

double StallRelaxation::update(double dt, bool following, double v_cmd, const Pose2& robot, double goal_distance)
{
  if (!allowed_ || !(dt > 0.0))
    return scale_;
  if (params_.progress_time > 0.0 && std::isfinite(goal_distance))
    updateProgress(dt, following, goal_distance);
  if (params_.stall_time <= 0.0)
  {
    recompute();
    return scale_;
  }
  if (standstill_scale_ < 1.0 && std::hypot(robot.x - anchor_.x, robot.y - anchor_.y) >= params_.resume_distance)
  {
    standstill_scale_ = 1.0;  // moving again: the personal spaces count in full (bar the no-progress form)
    stalled_for_ = 0.0;
  }
  if (!following || std::fabs(v_cmd) >= params_.stall_speed)
    stalled_for_ = 0.0;
  else
  {
    stalled_for_ += dt;
    if (stalled_for_ + 1e-9 >= params_.stall_time)
    {
      if (standstill_scale_ >= 1.0)
        anchor_ = robot;
      standstill_scale_ = std::max(params_.min_scale, standstill_scale_ * params_.relax_factor);
      stalled_for_ = 0.0;
    }
  }
  recompute();
  return scale_;
}

void StallRelaxation::updateProgress(double dt, bool following, double goal_distance)
{
  if (!have_mark_)
  {
    have_mark_ = true;
    mark_ = goal_distance;
    since_mark_ = 0.0;
    return;
  }
  if (goal_distance <= mark_ - params_.progress_distance)
  {
    mark_ = goal_distance;  // progress: the timer starts over and one step is undone
    since_mark_ = 0.0;
    if (progress_steps_ > 0)
      --progress_steps_;
    return;
  }
  if (!following)
    return;
  since_mark_ += dt;
  if (since_mark_ + 1e-9 >= params_.progress_time)
  {
    since_mark_ = 0.0;
    if (std::pow(params_.relax_factor, progress_steps_) > params_.min_scale + 1e-12)  // no steps below the floor
      ++progress_steps_;
  }
}

}  // namespace core
}  // namespace dwa_social
