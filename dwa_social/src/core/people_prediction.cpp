#include "dwa_social/core/people_prediction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dwa_social/core/validation.h"

namespace dwa_social
{
namespace core
{
social_layer::core::PersonState extrapolate(const social_layer::core::PersonState& person, double seconds)
{
  social_layer::core::PersonState out = person;
  out.x += person.vx * seconds;
  out.y += person.vy * seconds;
  return out;
}

double personalSpaceReach(const social_layer::core::PersonState& person,
                          const social_layer::core::PersonalSpaceParams& params, double robot_radius)
{
  namespace sl = social_layer::core;
  const sl::PersonalSpaceShape shape = sl::personalSpaceShape(person, params);
  const double sigma = std::max({ shape.sigma_front, shape.sigma_rear, shape.sigma_side });
  return std::max(sl::cutoffDistance(sigma, params), params.body_radius) + robot_radius;
}

void PredictionParams::validate() const
{
  requireParam(horizon > 0.0 && horizon <= 60.0, "prediction_horizon", horizon, "in (0, 60] (s)");
  requireParam(margin >= 0.0, "predicted_social_margin", margin, ">= 0 (m)");
  requireParam(norm_floor >= 0.0, "predicted_social_norm_floor", norm_floor, ">= 0 (cost*s)");
  requireParam(max_person_speed > 0.0 && std::isfinite(max_person_speed), "max_person_speed", max_person_speed,
               "> 0 (m/s)");
  requireParam(velocity_scale >= 0.0 && std::isfinite(velocity_scale), "predicted_social/velocity_scale",
               velocity_scale, ">= 0 (s; 0 = the social layer's)");
  try
  {
    personal_space.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(std::string("personal space of the prediction: ") + e.what());
  }
}

}  // namespace core
}  // namespace dwa_social
