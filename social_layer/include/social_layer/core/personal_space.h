// Personal space of a person as a cost function (Kirby's asymmetric Gaussian, "egg"):
//  - standing (speed < static_speed_threshold): f = exp(-|q-p|^2 / (2 sigma_static^2));
//  - moving: sigma_h = max(velocity_scale * s, sigma_min), sigma_s = side_ratio * sigma_h,
//    sigma_r = rear_ratio * sigma_h; with d_f, d_s the distances along / across the heading,
//    f = exp(-(d_f^2 / (2 sigma_f^2) + d_s^2 / (2 sigma_s^2))), sigma_f = sigma_h in front, sigma_r behind.
//  cost = round(amplitude * f) where >= cutoff, else no cost; cells within body_radius are lethal.
// Pure functions plus a renderer into a GridView shared by every host (own layered costmap and the
// costmap_2d adapter).
#pragma once

#include <cstdint>
#include <vector>

#include "social_layer/core/bounds.h"
#include "social_layer/core/grid_view.h"
#include "social_layer/core/personal_space_params.h"

namespace social_layer
{
namespace core
{
//! A person in the costmap's frame.
struct PersonState
{
  double x = 0.0;  // m
  double y = 0.0;  // m
  double vx = 0.0;  // m/s
  double vy = 0.0;  // m/s
  bool finite() const;
};

//! The Gaussian shape of one person's personal space.
struct PersonalSpaceShape
{
  bool moving = false;
  double heading = 0.0;  // rad, direction of motion
  double sigma_front = 0.5;  // m (sigma_h, or sigma_static when standing)
  double sigma_rear = 0.5;  // m (sigma_r, or sigma_static)
  double sigma_side = 0.5;  // m (sigma_s, or sigma_static)
};

PersonalSpaceShape personalSpaceShape(const PersonState& person, const PersonalSpaceParams& params);

//! Gaussian value f in (0, 1] of the shape at offset (dx, dy) (m) from the person.
double personalSpaceValue(const PersonalSpaceShape& shape, double dx, double dy);

//! Cost at world point (qx, qy): 254 within the body radius, round(amplitude * f) when >= cutoff,
//! else 0 (no cost).
std::uint8_t personalSpaceCost(const PersonState& person, const PersonalSpaceParams& params, double qx, double qy);

//! Distance (m) along an axis of standard deviation `sigma` at which the rounded cost drops below the
//! cutoff: sigma * sqrt(2 ln(amplitude / (cutoff - 0.5))).
double cutoffDistance(double sigma, const PersonalSpaceParams& params);

//! World box that contains every cell this person gives a cost (>= cutoff or lethal).
Bounds personalSpaceBounds(const PersonState& person, const PersonalSpaceParams& params);

//! Renders personal spaces into a grid. Holds a lookup table from the Gaussian exponent to the rounded
//! cost, so most cells need no exp(); cells near a rounding step are computed exactly, so the result
//! equals the formula to the unit.
class PersonalSpaceRenderer
{
public:
  //! @throws std::invalid_argument (via params.validate()) naming a bad parameter.
  explicit PersonalSpaceRenderer(const PersonalSpaceParams& params);

  const PersonalSpaceParams& params() const { return params_; }

  //! Combine one person's personal space into `grid` with max (NO_INFORMATION cells are overwritten),
  //! only inside `window` (half-open cell window).
  void render(GridView& grid, const PersonState& person, const CellWindow& window) const;

  //! Rounded cost for Gaussian exponent e = -ln f (0 when below the cutoff).
  std::uint8_t costOfExponent(double e) const;

private:
  PersonalSpaceParams params_;
  double max_exponent_;  // e above which the cost is below the cutoff
  double bin_scale_;  // bins per unit of exponent
  std::vector<std::uint8_t> bin_cost_hi_;  // cost at the bin's lower edge
  std::vector<std::uint8_t> bin_cost_lo_;  // cost at the bin's upper edge
};

//! Convenience: render with a one-off renderer (tests, tools).
void renderPersonalSpace(GridView& grid, const PersonState& person, const PersonalSpaceParams& params,
                         const CellWindow& window);

}  // namespace core
}  // namespace social_layer
