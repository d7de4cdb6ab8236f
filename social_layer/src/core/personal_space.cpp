// Personal-space cost model and renderer (see personal_space.h).
#include "social_layer/core/personal_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "social_layer/core/cost_values.h"

namespace social_layer
{
namespace core
{
namespace
{
void require(bool ok, const char* name, const std::string& what, double value)
{
  if (!ok)
    throw std::invalid_argument(std::string(name) + " " + what + ", got " + std::to_string(value));
}

std::uint8_t exactCost(double amplitude, double e)
{
  return static_cast<std::uint8_t>(std::floor(amplitude * std::exp(-e) + 0.5));
}

// Extent of a half ellipse along one world axis, relative to its centre.
// The half is {a cos t h + b sin t n : cos t >= 0} (front) or cos t <= 0 (rear); h, n are the axis
// components of the heading and its normal.
void halfEllipseExtent(double a, double b, double h, double n, bool front, double& lo, double& hi)
{
  const double A = a * h, B = std::abs(b * n);
  const double R = std::hypot(A, B);
  if (front)
  {
    hi = A >= 0.0 ? R : B;
    lo = A <= 0.0 ? -R : -B;
  }
  else
  {
    hi = A <= 0.0 ? R : B;
    lo = A >= 0.0 ? -R : -B;
  }
}
}  // namespace

void PersonalSpaceParams::validate() const
{
  require(amplitude > 0.0 && amplitude <= 252.0, "amplitude", "must be in (0, 252]", amplitude);
  require(cutoff >= 1.0 && cutoff <= amplitude, "cutoff", "must be in [1, amplitude]", cutoff);
  require(sigma_static > 0.0 && std::isfinite(sigma_static), "sigma_static", "must be > 0 m", sigma_static);
  require(static_speed_threshold >= 0.0 && std::isfinite(static_speed_threshold), "static_speed_threshold",
          "must be >= 0 m/s", static_speed_threshold);
  require(velocity_scale > 0.0 && std::isfinite(velocity_scale), "velocity_scale", "must be > 0 s", velocity_scale);
  require(sigma_min > 0.0 && std::isfinite(sigma_min), "sigma_min", "must be > 0 m", sigma_min);
  require(side_ratio > 0.0 && std::isfinite(side_ratio), "side_ratio", "must be > 0", side_ratio);
  require(rear_ratio > 0.0 && std::isfinite(rear_ratio), "rear_ratio", "must be > 0", rear_ratio);
  require(body_radius >= 0.0 && std::isfinite(body_radius), "body_radius", "must be >= 0 m", body_radius);
}

bool PersonState::finite() const
{
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(vx) && std::isfinite(vy);
}

PersonalSpaceShape personalSpaceShape(const PersonState& person, const PersonalSpaceParams& params)
{
  PersonalSpaceShape shape;
  const double speed = std::hypot(person.vx, person.vy);
  if (speed < params.static_speed_threshold)
  {
    shape.moving = false;
    shape.heading = 0.0;
    shape.sigma_front = shape.sigma_rear = shape.sigma_side = params.sigma_static;
    return shape;
  }
  shape.moving = true;
  shape.heading = std::atan2(person.vy, person.vx);
  shape.sigma_front = std::max(params.velocity_scale * speed, params.sigma_min);
  shape.sigma_side = params.side_ratio * shape.sigma_front;
  shape.sigma_rear = params.rear_ratio * shape.sigma_front;
  return shape;
}

double personalSpaceValue(const PersonalSpaceShape& shape, double dx, double dy)
{
  const double c = std::cos(shape.heading), s = std::sin(shape.heading);
  const double d_f = c * dx + s * dy;
  const double d_s = -s * dx + c * dy;
  const double sf = d_f >= 0.0 ? shape.sigma_front : shape.sigma_rear;
  return std::exp(-(d_f * d_f / (2.0 * sf * sf) + d_s * d_s / (2.0 * shape.sigma_side * shape.sigma_side)));
}

std::uint8_t personalSpaceCost(const PersonState& person, const PersonalSpaceParams& params, double qx, double qy)
{
  const double dx = qx - person.x, dy = qy - person.y;
  if (dx * dx + dy * dy <= params.body_radius * params.body_radius)
    return costs::LETHAL_OBSTACLE;
  const double f = personalSpaceValue(personalSpaceShape(person, params), dx, dy);
  const double cost = std::floor(params.amplitude * f + 0.5);
  return cost >= params.cutoff ? static_cast<std::uint8_t>(cost) : costs::FREE_SPACE;
}

double cutoffDistance(double sigma, const PersonalSpaceParams& params)
{
  const double fmin = (params.cutoff - 0.5) / params.amplitude;
  if (fmin >= 1.0)
    return 0.0;
  return sigma * std::sqrt(2.0 * std::log(1.0 / fmin));
}

Bounds personalSpaceBounds(const PersonState& person, const PersonalSpaceParams& params)
{
  const PersonalSpaceShape shape = personalSpaceShape(person, params);
  const double a_f = cutoffDistance(shape.sigma_front, params);
  const double a_r = cutoffDistance(shape.sigma_rear, params);
  const double b = cutoffDistance(shape.sigma_side, params);
  const double c = std::cos(shape.heading), s = std::sin(shape.heading);
  double lo_x, hi_x, lo_y, hi_y, lo, hi;
  // x axis: heading component c, normal component -s; y axis: s and c.
  halfEllipseExtent(a_f, b, c, -s, true, lo_x, hi_x);
  halfEllipseExtent(a_r, b, c, -s, false, lo, hi);
  lo_x = std::min(lo_x, lo);
  hi_x = std::max(hi_x, hi);
  halfEllipseExtent(a_f, b, s, c, true, lo_y, hi_y);
  halfEllipseExtent(a_r, b, s, c, false, lo, hi);
  lo_y = std::min(lo_y, lo);
  hi_y = std::max(hi_y, hi);
  const double rb = params.body_radius;
  Bounds box;
  box.expand(person.x + std::min(lo_x, -rb), person.y + std::min(lo_y, -rb));
  box.expand(person.x + std::max(hi_x, rb), person.y + std::max(hi_y, rb));
  return box;
}

PersonalSpaceRenderer::PersonalSpaceRenderer(const PersonalSpaceParams& params) : params_(params)
{
  params_.validate();
  const double fmin = (params_.cutoff - 0.5) / params_.amplitude;
  max_exponent_ = fmin < 1.0 ? -std::log(fmin) : 0.0;
  const int bins = 8192;
  bin_scale_ = max_exponent_ > 0.0 ? bins / max_exponent_ : 0.0;
  bin_cost_hi_.resize(bins + 1);
  bin_cost_lo_.resize(bins + 1);
  for (int k = 0; k <= bins; ++k)
  {
    const double e0 = bin_scale_ > 0.0 ? k / bin_scale_ : 0.0;
    const double e1 = bin_scale_ > 0.0 ? (k + 1) / bin_scale_ : 0.0;
    const std::uint8_t hi = exactCost(params_.amplitude, e0), lo = exactCost(params_.amplitude, e1);
    bin_cost_hi_[k] = hi >= params_.cutoff ? hi : costs::FREE_SPACE;
    bin_cost_lo_[k] = lo >= params_.cutoff ? lo : costs::FREE_SPACE;
  }
}

std::uint8_t PersonalSpaceRenderer::costOfExponent(double e) const
{
  if (!(e <= max_exponent_))
    return costs::FREE_SPACE;
  const int k = std::min(static_cast<int>(e * bin_scale_), static_cast<int>(bin_cost_hi_.size()) - 1);
  std::uint8_t cost = bin_cost_hi_[k];
  if (cost != bin_cost_lo_[k])
    cost = exactCost(params_.amplitude, e);  // a rounding step lies in this bin
  return cost >= params_.cutoff ? cost : costs::FREE_SPACE;
}

void PersonalSpaceRenderer::render(GridView& grid, const PersonState& person, const CellWindow& window) const
{
  if (!person.finite() || grid.data == nullptr)
    return;
  const Bounds box = personalSpaceBounds(person, params_);
  int x0, y0, xn, yn;
  grid.worldToMapNoBounds(box.min_x, box.min_y, x0, y0);
  grid.worldToMapNoBounds(box.max_x, box.max_y, xn, yn);
  x0 = std::max({ x0, window.min_i, 0 });
  y0 = std::max({ y0, window.min_j, 0 });
  xn = std::min({ xn + 1, window.max_i, static_cast<int>(grid.size_x) });
  yn = std::min({ yn + 1, window.max_j, static_cast<int>(grid.size_y) });
  if (xn <= x0 || yn <= y0)
    return;

  const PersonalSpaceShape shape = personalSpaceShape(person, params_);
  const float c = static_cast<float>(std::cos(shape.heading)), s = static_cast<float>(std::sin(shape.heading));
  const float kf = static_cast<float>(1.0 / (2.0 * shape.sigma_front * shape.sigma_front));
  const float kr = static_cast<float>(1.0 / (2.0 * shape.sigma_rear * shape.sigma_rear));
  const float ks = static_cast<float>(1.0 / (2.0 * shape.sigma_side * shape.sigma_side));
  const float res = static_cast<float>(grid.resolution);
  const float emax = static_cast<float>(max_exponent_);
  const double rb2 = params_.body_radius * params_.body_radius;
  const int n = xn - x0;
  // Pass 1 computes the Gaussian exponent of a whole row (branch-free, vectorised by the compiler);
  // pass 2 looks the cost up and combines it. Float is ample: the exponent is only needed to ~1e-4
  // and bins next to a rounding step are recomputed exactly in double.
  std::vector<float> e(static_cast<std::size_t>(n));
  const int last_bin = static_cast<int>(bin_cost_hi_.size()) - 1;
  for (int j = y0; j < yn; ++j)
  {
    double wx, wy;
    grid.mapToWorld(x0, j, wx, wy);
    const double dy = wy - person.y;
    const double dx0 = wx - person.x;
    const float f0 = static_cast<float>(std::cos(shape.heading) * dx0 + std::sin(shape.heading) * dy);
    const float s0 = static_cast<float>(-std::sin(shape.heading) * dx0 + std::cos(shape.heading) * dy);
    float* ep = e.data();
    for (int k = 0; k < n; ++k)
    {
      const float d_f = f0 + c * res * static_cast<float>(k);
      const float d_s = s0 - s * res * static_cast<float>(k);
      ep[k] = d_f * d_f * (d_f >= 0.0f ? kf : kr) + d_s * d_s * ks;
    }
    std::uint8_t* row = grid.data + static_cast<std::size_t>(j) * grid.size_x + x0;
    for (int k = 0; k < n; ++k)
    {
      if (!(ep[k] <= emax))
        continue;
      const int bin = std::min(static_cast<int>(ep[k] * static_cast<float>(bin_scale_)), last_bin);
      std::uint8_t cost = bin_cost_hi_[bin];
      if (cost != bin_cost_lo_[bin])
      {
        // Near a rounding step: the exact value in double.
        const double dx = dx0 + k * grid.resolution;
        const double d_f = std::cos(shape.heading) * dx + std::sin(shape.heading) * dy;
        const double d_s = -std::sin(shape.heading) * dx + std::cos(shape.heading) * dy;
        const double sf = d_f >= 0.0 ? shape.sigma_front : shape.sigma_rear;
        cost = costOfExponent(d_f * d_f / (2.0 * sf * sf) + d_s * d_s / (2.0 * shape.sigma_side * shape.sigma_side));
      }
      if (cost == costs::FREE_SPACE)
        continue;
      std::uint8_t& old = row[k];
      if (old == costs::NO_INFORMATION || old < cost)
        old = cost;
    }
    // The body disc is lethal.
    if (dy * dy <= rb2)
    {
      const double half = std::sqrt(rb2 - dy * dy);
      int i0, i1, unused;
      grid.worldToMapNoBounds(person.x - half, wy, i0, unused);
      grid.worldToMapNoBounds(person.x + half, wy, i1, unused);
      for (int i = std::max(i0, x0); i <= std::min(i1, xn - 1); ++i)
      {
        double cx, cy;
        grid.mapToWorld(i, j, cx, cy);
        if ((cx - person.x) * (cx - person.x) + dy * dy <= rb2)
          row[i - x0] = costs::LETHAL_OBSTACLE;
      }
    }
  }
}

void renderPersonalSpace(GridView& grid, const PersonState& person, const PersonalSpaceParams& params,
                         const CellWindow& window)
{
  PersonalSpaceRenderer(params).render(grid, person, window);
}

}  // namespace core
}  // namespace social_layer
