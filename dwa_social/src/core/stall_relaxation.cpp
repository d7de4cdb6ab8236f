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
}

StallRelaxation::StallRelaxation(const StallRelaxationParams& params) : params_(params)
{
  params_.validate();
}

void StallRelaxation::setParams(const StallRelaxationParams& params)
{
  params.validate();
  params_ = params;
  if (params_.stall_time <= 0.0)
    reset();
}

void StallRelaxation::reset()
{
  stalled_for_ = 0.0;
  scale_ = 1.0;
}

void StallRelaxation::allow(bool allowed)
{
  allowed_ = allowed;
  if (!allowed)
    reset();
}

double StallRelaxation::update(double dt, bool following, double v_cmd, const Pose2& robot)
{
  if (params_.stall_time <= 0.0 || !allowed_ || !(dt > 0.0))
    return scale_;
  if (relaxed() && std::hypot(robot.x - anchor_.x, robot.y - anchor_.y) >= params_.resume_distance)
    reset();  // moving again: the personal spaces count in full
  if (!following || std::fabs(v_cmd) >= params_.stall_speed)
  {
    stalled_for_ = 0.0;
    return scale_;
  }
  stalled_for_ += dt;
  if (stalled_for_ + 1e-9 >= params_.stall_time)
  {
    if (!relaxed())
      anchor_ = robot;
    scale_ = std::max(params_.min_scale, scale_ * params_.relax_factor);
    stalled_for_ = 0.0;
  }
  return scale_;
}

}  // namespace core
}  // namespace dwa_social
