// Path alignment: distance (m) from the predicted pose to the global plan, read from a distance
// transform seeded with the plan's cells (computed once per cycle in prepare()). Subtracted from G.
// Without a plan every candidate scores 0.
#pragma once

#include <cstdint>
#include <vector>

#include "dwa_social/core/critic.h"
#include "dwa_social/core/distance_transform.h"

namespace dwa_social
{
namespace critics
{
class PathAlignmentCritic : public core::Critic
{
public:
  PathAlignmentCritic(double weight, double norm_floor) : Critic("path", weight), floor_(norm_floor) {}
  void setNormalisationFloor(double f) { floor_ = f; }
  bool isCost() const override { return true; }
  double normalisationFloor() const override { return floor_; }
  void prepare(const core::CriticContext& ctx) override;
  core::CriticScore score(const core::Trajectory& traj, const core::FootprintStats& stats) const override;

private:
  double floor_;
  bool active_ = false;
  social_layer::core::GridView grid_;
  std::vector<std::uint8_t> seeds_;
  core::DistanceTransform distance_;
  double off_grid_distance_ = 0.0;  // m, for predicted poses off the local grid
};

}  // namespace critics
}  // namespace dwa_social
