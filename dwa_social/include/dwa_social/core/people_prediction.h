// People as an input to the planner: each person's state in the local costmap's frame (x, y, vx, vy)
// and its age (s from the measurement to the start of this control cycle), extrapolated with constant
// velocity; and the parameters of the predictive social critic (critics/predicted_social.h).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "social_layer/core/personal_space.h"
#include "social_layer/core/personal_space_params.h"

namespace dwa_social
{
namespace core
{
//! One tracked person handed to the planner for one control cycle.
struct PredictedPerson
{
  social_layer::core::PersonState state;  // m, m/s, local costmap frame, at the measurement stamp
  double age = 0.0;  // s, cycle start - measurement stamp (negative: clamped to 0 by the planner)
};

//! The person `seconds` after its measurement stamp under constant velocity (same velocity).
social_layer::core::PersonState extrapolate(const social_layer::core::PersonState& person, double seconds);

//! Is a tracked person usable by the prediction: finite state and age, measured at most `horizon` ago?
inline bool predictable(const PredictedPerson& p, double horizon)
{
  return p.state.finite() && std::isfinite(p.age) && p.age <= horizon;
}

//! The person `t` s into a rollout, i.e. `age + t` after its measurement, under constant velocity;
//! false (and `out` untouched) when that is beyond `horizon` (s). The predictive critics' one loop step.
inline bool predictAt(const social_layer::core::PersonState& person, double age, double t, double horizon,
                      social_layer::core::PersonState& out)
{
  const double te = age + t;
  if (te > horizon)
    return false;
  out = extrapolate(person, te);
  return true;
}

//! m, the farthest the person's personal space reaches from its centre (the cutoff distance of its
//! widest sigma, at least the lethal body) plus `robot_radius`: a robot centre farther away is not
//! touched by it. Constant velocity keeps the egg's shape, so one value serves every prediction time.
double personalSpaceReach(const social_layer::core::PersonState& person,
                          const social_layer::core::PersonalSpaceParams& params, double robot_radius);

//! What Planner::setPeople kept.
struct PeopleInput
{
  std::size_t accepted = 0;
  std::size_t skipped_non_finite = 0;  // NaN/inf position, velocity or age: skipped
  std::size_t skipped_too_fast = 0;  // speed above PredictionParams::max_person_speed: skipped
};

//! Parameters of the predictive social critic.
struct PredictionParams
{
  //! s, a person is extrapolated at most this long after its stamp (age + rollout time); rollout poses
  //! later than that are not scored by the critic. > 0.
  double horizon = 3.0;
  //! m, a trajectory is rejected when the robot's circumscribed circle comes closer than
  //! body_radius + margin to a predicted person. >= 0.
  double margin = 0.1;
  //! cost*s, the predicted social term is normalised by max(largest among candidates, floor). >= 0.
  double norm_floor = 150.0;
  //! The personal-space model, the same values as the social layer (loaded from its namespace).
  social_layer::core::PersonalSpaceParams personal_space;
  //! m/s, people faster than this are implausible and not predicted (the navigator uses the social layer's
  //! max_person_speed, which does not draw them either). > 0.
  double max_person_speed = 5.0;
  //! s, the egg's velocity_scale at the predicted positions (sigma_h = max(velocity_scale * speed, sigma_min),
  //! sigma_s and sigma_r in proportion): the walker's motion over the rollout is already in the prediction,
  //! so the egg drawn around each predicted position need not stretch as far again. 0 = the social
  //! layer's velocity_scale (the paper's egg, 2 s). >= 0, default 1.0 (crowd dev set, session 7).
  double velocity_scale = 1.0;

  //! The personal-space model the prediction scores: personal_space with velocity_scale applied.
  social_layer::core::PersonalSpaceParams predictedPersonalSpace() const
  {
    social_layer::core::PersonalSpaceParams ps = personal_space;
    if (velocity_scale > 0.0)
      ps.velocity_scale = velocity_scale;
    return ps;
  }
  //! m, the centre distance to a predicted person below which the robot passes too close: body_radius +
  //! margin + the robot's circumscribed radius (predicted_social's rejection, the evasion's trigger, the
  //! room the passing side needs beside a walker's line).
  double tooCloseDistance(double robot_radius) const { return personal_space.body_radius + margin + robot_radius; }

  //! @throws std::invalid_argument naming the parameter.
  void validate() const;
};

}  // namespace core
}  // namespace dwa_social
