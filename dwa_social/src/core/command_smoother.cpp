#include "dwa_social/core/command_smoother.h"

#include <cmath>
#include <stdexcept>

#include "dwa_social/core/validation.h"

namespace dwa_social
{
namespace core
{
int smoothingSubsteps(double controller_frequency, double smoothing_frequency)
{
  requireParam(controller_frequency > 0.0, "controller_frequency", controller_frequency, "> 0 (Hz)");
  const double ratio = smoothing_frequency / controller_frequency;
  const double whole = std::round(ratio);
  requireParam(std::isfinite(ratio) && whole >= 1.0 && whole <= 20.0 && std::fabs(ratio - whole) <= 1e-6 * whole,
               "smoothing_frequency", smoothing_frequency,
               "a whole multiple (1 to 20 times) of controller_frequency (Hz)");
  return static_cast<int>(whole);
}

CommandSmoother::CommandSmoother(int substeps) : substeps_(substeps)
{
  requireParam(substeps >= 1, "smoothing_frequency", substeps, "at least controller_frequency (substeps >= 1)");
  step_ = substeps_;
}

bool CommandSmoother::setTarget(double v, double w)
{
  if (!std::isfinite(v) || !std::isfinite(w))
    return false;
  from_ = last_;
  target_ = { v, w };
  step_ = 0;
  return true;
}

VelocityCommand CommandSmoother::next()
{
  if (step_ < substeps_)
    ++step_;
  const double a = static_cast<double>(step_) / substeps_;
  last_ = { from_.v + a * (target_.v - from_.v), from_.w + a * (target_.w - from_.w) };
  if (step_ == substeps_)
    last_ = target_;  // exactly the planner's command at the end of the ramp
  return last_;
}

void CommandSmoother::stop()
{
  from_ = target_ = last_ = VelocityCommand{};
  step_ = substeps_;
}

}  // namespace core
}  // namespace dwa_social
