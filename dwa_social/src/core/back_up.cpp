#include "dwa_social/core/back_up.h"

#include <cmath>

#include "dwa_social/core/validation.h"

namespace dwa_social
{
namespace core
{
void BackUpParams::validate() const
{
  requireParam(after >= 0.0 && std::isfinite(after), "back_up_after", after, ">= 0 (s, 0 = off)");
  requireParam(distance > 0.0 && distance <= 5.0, "back_up_distance", distance, "in (0, 5] (m)");
  requireParam(speed > 0.0 && speed <= 2.0, "back_up_speed", speed, "in (0, 2] (m/s)");
  requireParam(max_per_goal >= 1 && max_per_goal <= 1000, "back_up_max", max_per_goal, "in [1, 1000] (count)");
}

BackUp::BackUp(const BackUpParams& params) : params_(params)
{
  params_.validate();
}

void BackUp::setParams(const BackUpParams& params)
{
  params.validate();
  params_ = params;
  end();
}

void BackUp::end()
{
  active_ = false;
  cornered_for_ = 0.0;
  active_for_ = 0.0;
}

void BackUp::stop()
{
  end();
}

void BackUp::reset()
{
  end();
  count_ = 0;
  travelled_ = 0.0;
}

bool BackUp::update(double dt, bool cornered, const Pose2& robot)
{
  if (params_.after <= 0.0)
  {
    end();
    return false;
  }
  if (active_)
  {
    active_for_ += dt;
    travelled_ = std::hypot(robot.x - start_.x, robot.y - start_.y);
    if (travelled_ < params_.distance && active_for_ < timeout())
      return true;
    end();
    return false;
  }
  cornered_for_ = cornered ? cornered_for_ + dt : 0.0;
  // (a small tolerance: `after` s of control periods summed in floating point)
  if (cornered_for_ + 1e-9 < params_.after || count_ >= params_.max_per_goal)
    return false;
  active_ = true;
  ++count_;
  cornered_for_ = 0.0;
  active_for_ = 0.0;
  travelled_ = 0.0;
  start_ = robot;
  return true;
}

}  // namespace core
}  // namespace dwa_social
