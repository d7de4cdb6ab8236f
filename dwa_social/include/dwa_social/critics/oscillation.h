// Oscillation guard (as DWB's OscillationCritic): once the chosen command flips the sign of v or w, a
// trajectory that would flip that sign back is rejected until the robot has travelled reset_dist or
// turned reset_angle since the flip. Contributes no score.
#pragma once

#include "dwa_social/core/critic.h"

namespace dwa_social
{
namespace critics
{
class OscillationCritic : public core::Critic
{
public:
  OscillationCritic(double reset_dist, double reset_angle);
  void setResets(double reset_dist, double reset_angle);
  bool isCost() const override { return false; }
  core::CriticScore score(const core::Trajectory& traj, const core::FootprintStats& stats) const override;
  void onCommand(const core::Pose2& pose, double v, double w) override;
  void reset() override;

private:
  struct Axis
  {
    int last_sign = 0;  // sign of the last non-zero command
    int forbidden_sign = 0;  // sign refused until the reset (0: none)
  };
  static int sign(double x, double eps);

  double reset_dist_;
  double reset_angle_;
  Axis v_axis_, w_axis_;
  core::Pose2 flip_pose_;
  bool flipped_ = false;
};

}  // namespace critics
}  // namespace dwa_social
