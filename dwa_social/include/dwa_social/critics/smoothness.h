// Smoothness ("smoothness"): a cost for reversing the turn direction. With w_ref the last commanded turn
// rate with a direction (|w| >= kDeadband; up to kHoldCommands commands nearer zero keep the previous one,
// so easing through zero does not escape the cost; the measured w before the first command of a goal),
// the raw value of a
// trajectory is
//   max(0, -w * sign(w_ref))   (rad/s; 0 when |w_ref| < kDeadband),
// i.e. how far w goes to the other side of zero. Easing off towards w = 0 or turning on in the same
// direction costs nothing, so the critic neither locks the robot into a turn nor resists straightening
// out; it only damps the cycle-to-cycle sign flips of w that small cost differences of the social terms
// (and each global replan) otherwise cause. Subtracted from G, normalised by max(largest, floor) with
// floor = the half-width of the dynamic window in w (acc_lim_theta x control period), so reversing by what
// one control period allows costs the whole weight.
#pragma once

#include "dwa_social/core/critic.h"

namespace dwa_social
{
namespace critics
{
class SmoothnessCritic : public core::Critic
{
public:
  static constexpr double kDeadband = 0.05;  // rad/s, a reference below this has no direction
  static constexpr int kHoldCommands = 10;  // commands near zero for which the last direction is kept (1 s)

  //! @param floor_w rad/s, normalisation floor (> 0), normally acc_lim_theta * control_period.
  SmoothnessCritic(double weight, double floor_w);
  void setNormalisationFloor(double floor_w) { floor_w_ = floor_w; }
  bool isCost() const override { return true; }
  double normalisationFloor() const override { return floor_w_; }
  void prepare(const core::CriticContext& ctx) override;
  core::CriticScore score(const core::Trajectory& traj, const core::FootprintStats& stats) const override;
  void onCommand(const core::Pose2& pose, double v, double w) override;
  void reset() override
  {
    has_command_ = false;
    held_ = 0;
  }

  //! The reference turn rate of this cycle (tests), rad/s.
  double reference() const { return w_ref_; }

private:
  double floor_w_;
  bool has_command_ = false;
  double last_w_ = 0.0;  // rad/s, last commanded w
  double w_ref_ = 0.0;  // rad/s, this cycle's reference
  int held_ = 0;  // commands near zero since last_w_ was set
};

}  // namespace critics
}  // namespace dwa_social
