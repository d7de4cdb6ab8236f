// Predicted social cost ("predicted_social"): the snapshot costmap only holds where people are now, so a
// person walking across the robot's path looks like a static egg. This critic advances every tracked
// person to the time t of each rollout pose (constant velocity, from its stamp: age + t, at most
// prediction_horizon) and evaluates the personal-space cost of the person there with the social
// layer's own function (social_layer::core::personalSpaceCost, the very model the layer renders; its egg
// shortened by predicted_social/velocity_scale when that is set) at the
// point of the robot's circumscribed circle nearest to the person. Per pose the highest cost over the
// people is taken (as the costmap combines people with max) and multiplied by dt; summed over the poses
// (k >= 1, like the social critic) it is the raw value in cost*s, subtracted from G.
// A trajectory is rejected when the circumscribed circle at time t comes closer than
// body_radius + margin to a predicted person (the detail is t, s) — unless it stands still (|v| below
// kInPlaceSpeed): standing still cannot bring the robot closer to anybody, so it is only scored.
// Weight 0 disables the critic entirely (no cost, no rejection), so the planner behaves as without it.
// Per cycle: people whose personal space cannot reach the pose (squared distance test against the cutoff
// extent of their egg plus the robot radius) are skipped before any exp().
#pragma once

#include <vector>

#include "dwa_social/core/critic.h"
#include "dwa_social/core/people_prediction.h"

namespace dwa_social
{
namespace critics
{
class PredictedSocialCritic : public core::Critic
{
public:
  static constexpr const char* kRejectReason =
      "robot comes within body_radius + predicted_social_margin of a predicted person at this time along the "
      "trajectory (s)";

  static constexpr double kInPlaceSpeed = 1e-3;  // m/s, below: the trajectory stands still

  //! @throws std::invalid_argument (params.validate()).
  PredictedSocialCritic(double weight, const core::PredictionParams& params);
  void setParams(const core::PredictionParams& params);
  bool isCost() const override { return true; }
  double normalisationFloor() const override { return params_.norm_floor; }
  void prepare(const core::CriticContext& ctx) override;
  core::CriticScore score(const core::Trajectory& traj, const core::FootprintStats& stats) const override;

  //! People considered this cycle (tests).
  std::size_t activePeople() const { return people_.size(); }

private:
  //! The person's (at `at`) personal-space cost at the point of the robot's circle centred on (x, y)
  //! nearest them (their centre itself when the circle covers it); d_sq = squared centre distance.
  std::uint8_t costAtRobot(const social_layer::core::PersonState& at, double x, double y, double d_sq) const;

  struct Person
  {
    social_layer::core::PersonState state;  // at its stamp
    double age;  // s, >= 0
    double reach_sq;  // m^2, (cutoff extent of the personal space + robot radius)^2
    std::uint8_t floor;  // the person's cost at the goal now (see CostmapView::setSocialFloor), not scored
  };
  core::PredictionParams params_;
  social_layer::core::PersonalSpaceParams space_;  // params_.predictedPersonalSpace()
  double robot_radius_ = 0.0;  // m, circumscribed radius of the footprint
  double reject_sq_ = 0.0;  // m^2, (body_radius + margin + robot radius)^2
  std::vector<Person> people_;
};

}  // namespace critics
}  // namespace dwa_social
