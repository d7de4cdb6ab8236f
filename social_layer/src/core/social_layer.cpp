// The social layer core (see social_layer.h).
#include "social_layer/core/social_layer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace social_layer
{
namespace core
{
void SocialLayerParams::validate() const
{
  personal_space.validate();
  if (!(keep_time > 0.0) || !std::isfinite(keep_time))
    throw std::invalid_argument("keep_time must be > 0 s, got " + std::to_string(keep_time));
  if (!(max_person_range > 0.0) || !std::isfinite(max_person_range))
    throw std::invalid_argument("max_person_range must be > 0 m, got " + std::to_string(max_person_range));
  if (!(max_person_speed > 0.0) || !std::isfinite(max_person_speed))
    throw std::invalid_argument("max_person_speed must be > 0 m/s, got " + std::to_string(max_person_speed));
}

SocialLayer::SocialLayer(const SocialLayerParams& params, Clock clock)
  : params_(params), renderer_(params.personal_space), clock_(std::move(clock))
{
  params_.validate();
  if (!clock_)
    throw std::invalid_argument("SocialLayer needs a clock");
}

PeopleUpdate SocialLayer::setPeople(const std::vector<PersonState>& people, double stamp)
{
  PeopleUpdate result;
  std::vector<PersonState> kept;
  kept.reserve(people.size());
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& p : people)
  {
    if (!p.finite())
      ++result.skipped_non_finite;
    else if (std::hypot(p.vx, p.vy) > params_.max_person_speed)
      ++result.skipped_too_fast;
    else if (!params_.draw_moving_people &&
             std::hypot(p.vx, p.vy) >= params_.personal_space.static_speed_threshold)
      ++result.skipped_moving;
    else
      kept.push_back(p);
  }
  result.accepted = kept.size();
  people_.swap(kept);
  stamp_ = stamp;
  have_people_ = true;
  expiry_reason_.clear();
  return result;
}

void SocialLayer::setParams(const SocialLayerParams& params)
{
  params.validate();
  PersonalSpaceRenderer renderer(params.personal_space);
  std::lock_guard<std::mutex> lock(mutex_);
  params_ = params;
  renderer_ = renderer;
}

SocialLayerParams SocialLayer::params() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return params_;
}

void SocialLayer::expire(double now)
{
  if (!have_people_ || people_.empty())
    return;
  const double age = now - stamp_;
  std::ostringstream why;
  if (age > params_.keep_time)
    why << "people are " << age << " s old (keep_time " << params_.keep_time << " s)";
  else if (age < -params_.keep_time)
    why << "clock jumped backwards: people stamped " << -age << " s in the future";
  else
    return;
  expiry_reason_ = why.str();
  people_.clear();
}

void SocialLayer::updateBounds(double robot_x, double robot_y, double, double* min_x, double* min_y, double* max_x,
                               double* max_y)
{
  std::lock_guard<std::mutex> lock(mutex_);
  expire(clock_());
  // Implausibly far people (a diverged track, a unit error) would stretch the box over the whole grid.
  const std::size_t before = people_.size();
  const double range = params_.max_person_range;
  people_.erase(std::remove_if(people_.begin(), people_.end(),
                               [&](const PersonState& p) {
                                 return !(std::hypot(p.x - robot_x, p.y - robot_y) <= range);
                               }),
                people_.end());
  dropped_too_far_ += before - people_.size();
  Bounds box;
  for (const auto& p : people_)
    box.expand(personalSpaceBounds(p, params_.personal_space));
  // Repaint where people were last cycle, so cells they left are cleared.
  Bounds with_last = box;
  with_last.expand(last_bounds_);
  with_last.growInto(min_x, min_y, max_x, max_y);
  last_bounds_ = box;
}

void SocialLayer::renderInto(GridView& grid, const CellWindow& window) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& p : people_)
    renderer_.render(grid, p, window);
}

void SocialLayer::updateCosts(Costmap& master, int min_i, int min_j, int max_i, int max_j)
{
  if (!enabled_)
    return;
  GridView view = master.view();
  renderInto(view, CellWindow{ min_i, min_j, max_i, max_j });
}

void SocialLayer::reset()
{
  std::lock_guard<std::mutex> lock(mutex_);
  people_.clear();
  have_people_ = false;
}

std::vector<PersonState> SocialLayer::people() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return people_;
}

std::size_t SocialLayer::droppedTooFar() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_too_far_;
}

std::string SocialLayer::lastExpiryReason() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return expiry_reason_;
}

}  // namespace core
}  // namespace social_layer
