// Passing side ("passing"): keep to the right of an oncoming person, as people do in a corridor. A
// tracked person is oncoming when it walks (speed >= 0.3 m/s and >= static_speed_threshold; a standing
// person's jittering track velocity does not count)
// against the robot's heading (angle between the person's velocity and the robot's heading at the cycle
// start > 120 deg) and is ahead of the robot. For every rollout pose at time t (t + age <=
// prediction_horizon) that is still in front of the person predicted to that time (constant velocity)
// and within the reach of its personal space, the cost is
//   max(0, passing_offset - d_s) x dt,   d_s = (q - p(t)) . (-sin theta, cos theta),
// the offset of the pose to the person's left (the robot's right when they face each other), m; summed
// over the poses (m*s), subtracted from G, normalised by max(largest, passing_offset x sim_time). A pose
// far enough to the person's left costs nothing; one on the person's line or to its right costs more the
// farther right it is, so the robot moves over early instead of meeting the person head-on and stalling.
// Weight 0 or no oncoming person: 0 for every trajectory. Never rejects.
#pragma once

#include <vector>

#include "dwa_social/core/critic.h"
#include "dwa_social/core/people_prediction.h"

namespace dwa_social
{
namespace critics
{
class PassingSideCritic : public core::Critic
{
public:
  //! @param offset m, wanted lateral offset to an oncoming person's left (> 0).
  //! @param floor m*s, normalisation floor (>= 0), normally offset * sim_time.
  PassingSideCritic(double weight, double offset, double floor, const core::PredictionParams& prediction);
  void setParams(double offset, double floor, const core::PredictionParams& prediction);
  bool isCost() const override { return true; }
  double normalisationFloor() const override { return floor_; }
  void prepare(const core::CriticContext& ctx) override;
  core::CriticScore score(const core::Trajectory& traj, const core::FootprintStats& stats) const override;

  //! Oncoming people considered this cycle (tests).
  std::size_t oncomingPeople() const { return people_.size(); }

private:
  struct Person
  {
    social_layer::core::PersonState state;  // at its stamp
    double age;  // s
    double c, s;  // cos, sin of the walking direction
    double reach_sq;  // m^2, (cutoff extent of the personal space + robot radius)^2
  };
  double offset_;
  double floor_;
  core::PredictionParams prediction_;
  std::vector<Person> people_;
};

}  // namespace critics
}  // namespace dwa_social
