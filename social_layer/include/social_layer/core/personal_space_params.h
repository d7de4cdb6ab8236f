// Parameters of the personal-space model (one struct; the YAML in config/ and the README table mirror it).
// The sigmas are standard deviations in metres (the paper calls them "variances").
#pragma once

namespace social_layer
{
namespace core
{
struct PersonalSpaceParams
{
  double amplitude = 252.0;  // cost at the person's centre, (0, 252]
  double cutoff = 10.0;  // cost units; cells whose rounded cost is below are left untouched, [1, amplitude]
  double sigma_static = 0.5;  // m, sigma of the round Gaussian of a standing person, > 0
  double static_speed_threshold = 0.1;  // m/s, below this speed a person counts as standing, >= 0
  double velocity_scale = 2.0;  // s, sigma_h = max(velocity_scale * speed, sigma_min), > 0
  double sigma_min = 0.5;  // m, lower bound of sigma_h, > 0
  double side_ratio = 2.0 / 3.0;  // sigma_s = side_ratio * sigma_h, > 0
  double rear_ratio = 0.5;  // sigma_r = rear_ratio * sigma_h, > 0
  double body_radius = 0.25;  // m, cells within are lethal (254), >= 0

  //! @throws std::invalid_argument naming the parameter and the allowed range.
  void validate() const;
};

}  // namespace core
}  // namespace social_layer
