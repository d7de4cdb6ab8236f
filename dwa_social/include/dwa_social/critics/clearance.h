// Clearance, Fox's "dist": the smallest distance (m) from the footprint to the nearest lethal cell over
// the trajectory, clearance_max when nothing is nearer (computed by CostmapView from one distance
// transform per cycle). Higher is better.
#pragma once

#include "dwa_social/core/critic.h"

namespace dwa_social
{
namespace critics
{
class ClearanceCritic : public core::Critic
{
public:
  explicit ClearanceCritic(double weight) : Critic("clearance", weight) {}
  bool isCost() const override { return false; }
  core::CriticScore score(const core::Trajectory& traj, const core::FootprintStats& stats) const override;
};

}  // namespace critics
}  // namespace dwa_social
