// The social layer (ROS-free): the people currently known, in the costmap frame, rendered as personal
// space. People older than keep_time are dropped; an empty set clears the layer; the previous cycle's
// box is merged into the bounds so cells a person has left are repainted (no ghosts). Implausible people
// are never drawn: faster than max_person_speed (refused by setPeople) or farther than max_person_range
// from the robot (dropped by updateBounds, where the robot pose is known); both are counted. With
// draw_moving_people false only standing people (speed below static_speed_threshold) are drawn: for a
// global costmap, where a walker's zone at the time of planning is not where he will be when the robot
// gets there (the local planner predicts walkers); the moving ones are counted, not drawn.
#pragma once

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "social_layer/core/layer.h"
#include "social_layer/core/personal_space.h"

namespace social_layer
{
namespace core
{
struct SocialLayerParams
{
  PersonalSpaceParams personal_space;
  double keep_time = 1.0;  // s, people whose stamp is older are dropped, > 0
  double max_person_range = 50.0;  // m, people farther from the robot are implausible (not drawn), > 0
  double max_person_speed = 5.0;  // m/s, faster people are implausible (not drawn), > 0
  bool draw_moving_people = true;  // false: people at or above static_speed_threshold are not drawn
  //! @throws std::invalid_argument naming the parameter.
  void validate() const;
};

//! Result of handing a new set of people to the layer.
struct PeopleUpdate
{
  std::size_t accepted = 0;
  std::size_t skipped_non_finite = 0;  // NaN/inf position or velocity: skipped
  std::size_t skipped_too_fast = 0;  // speed above max_person_speed: skipped
  std::size_t skipped_moving = 0;  // walking while draw_moving_people is false: not drawn (not a problem)
};

class SocialLayer : public Layer
{
public:
  using Clock = std::function<double()>;  // seconds, same time base as the people stamps

  SocialLayer(const SocialLayerParams& params, Clock clock);

  //! Replace the known people (already in the costmap frame) measured at `stamp` (s).
  PeopleUpdate setPeople(const std::vector<PersonState>& people, double stamp);
  //! Live parameter change (dynamic_reconfigure); the next cycle repaints everything affected.
  void setParams(const SocialLayerParams& params);
  SocialLayerParams params() const;

  void updateBounds(double robot_x, double robot_y, double robot_yaw, double* min_x, double* min_y,
                    double* max_x, double* max_y) override;
  void updateCosts(Costmap& master, int min_i, int min_j, int max_i, int max_j) override;
  void reset() override;

  //! People rendered in the last cycle (after expiry).
  std::vector<PersonState> people() const;
  //! Why the people were last dropped ("" when they were not): stale stamp or clock jump.
  std::string lastExpiryReason() const;
  //! People dropped so far (since construction) for being farther than max_person_range from the robot.
  std::size_t droppedTooFar() const;

  // Same personal-space rendering for any grid (used by the costmap_2d adapter on its master grid).
  void renderInto(GridView& grid, const CellWindow& window) const;

private:
  void expire(double now);

  mutable std::mutex mutex_;
  SocialLayerParams params_;
  PersonalSpaceRenderer renderer_;
  Clock clock_;
  std::vector<PersonState> people_;
  double stamp_ = 0.0;
  bool have_people_ = false;
  Bounds last_bounds_;
  std::string expiry_reason_;
  std::size_t dropped_too_far_ = 0;
};

}  // namespace core
}  // namespace social_layer
