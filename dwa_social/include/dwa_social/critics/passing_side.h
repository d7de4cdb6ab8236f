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
//
// The side has to exist: where the person's left leaves no room (an inattentive walker near the
// right-hand wall of a 1.9 m corridor: keeping right would squeeze the robot between him and the wall,
// and the dev suite's head_on_1001 ended in a contact there), the critic asks for his right instead.
// Room on a side is measured in the costmap at the points of the person's line level with the robot
// and halfway to it: the robot centre stepped sideways from the line, cell by cell, must not collide
// (the CostmapView convention) for body_radius + predicted_social_margin + the robot's circumscribed
// radius (what predicted_social needs to let it pass). Left when the left has room, else right when
// the right has, else left (then no side passes: predicted_social and the navigator's waiting decide).
// Without a costmap grid (tests, or none yet) the left.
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
  //! +1 when the robot is to pass the i-th oncoming person on its left (keep right), -1 on its right.
  int passingSide(std::size_t i) const { return people_.at(i).side; }

private:
  struct Person
  {
    social_layer::core::PersonState state;  // at its stamp
    double age;  // s
    double c, s;  // cos, sin of the walking direction
    double reach_sq;  // m^2, (cutoff extent of the personal space + robot radius)^2
    int side;  // +1: pass on the person's left (keep right), -1: on its right (no room on the left)
  };
  int chooseSide(const core::CriticContext& ctx, const social_layer::core::PersonState& p, double c, double s,
                 double needed) const;
  double offset_;
  double floor_;
  core::PredictionParams prediction_;
  std::vector<Person> people_;
};

}  // namespace critics
}  // namespace dwa_social
