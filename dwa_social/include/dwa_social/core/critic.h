// Base of the objective's terms (DWB-style critics): each has a name and a weight, may precompute per
// cycle (prepare), scores one trajectory to a raw value or rejects it with a reason, and is normalised
// over the candidate set (Fox et al.: every term divided by its largest value among the candidates, so
// each lies in [0, 1]; normalisationFloor() keeps tiny differences from being blown up to the full range).
#pragma once

#include <string>
#include <vector>

#include "dwa_social/core/costmap_view.h"
#include "dwa_social/core/global_path.h"
#include "dwa_social/core/kinematic_limits.h"
#include "dwa_social/core/people_prediction.h"
#include "dwa_social/core/trajectory.h"

namespace dwa_social
{
namespace core
{
//! What a critic may look at in one control cycle (all in the local costmap's frame).
struct CriticContext
{
  Pose2 robot;  // m, rad
  double v = 0.0;  // m/s, current
  double w = 0.0;  // rad/s, current
  const Path2* plan = nullptr;  // global plan (may be empty)
  std::size_t plan_nearest = 0;  // plan vertex nearest to the robot
  Pose2 goal;
  const CostmapView* view = nullptr;
  const KinematicLimits* limits = nullptr;
  const std::vector<PredictedPerson>* people = nullptr;  // tracked people (ages clamped >= 0); may be empty
};

//! A critic's verdict on one trajectory: a raw value, or a rejection with a static reason (and the
//! number behind it, e.g. the time along the trajectory, reported by Rejection::describe()).
struct CriticScore
{
  bool ok = true;
  double raw = 0.0;
  const char* reason = "";
  double detail = 0.0;
  static CriticScore value(double raw) { return CriticScore{ true, raw, "", 0.0 }; }
  static CriticScore reject(const char* reason, double detail = 0.0) { return CriticScore{ false, 0.0, reason, detail }; }
};

class Critic
{
public:
  Critic(std::string name, double weight) : name_(std::move(name)), weight_(weight) {}
  virtual ~Critic() = default;

  const std::string& name() const { return name_; }
  double weight() const { return weight_; }
  void setWeight(double weight) { weight_ = weight; }

  //! Costs are subtracted from G, benefits added.
  virtual bool isCost() const = 0;
  //! Normalisation divides by max(largest raw value among the candidates, this floor).
  virtual double normalisationFloor() const { return 0.0; }
  //! Once per cycle before scoring.
  virtual void prepare(const CriticContext& /*ctx*/) {}
  virtual CriticScore score(const Trajectory& traj, const FootprintStats& stats) const = 0;
  //! The command chosen this cycle (for critics with memory); `pose` is the robot pose.
  virtual void onCommand(const Pose2& /*pose*/, double /*v*/, double /*w*/) {}
  //! New goal: forget memory.
  virtual void reset() {}

private:
  std::string name_;
  double weight_;
};

}  // namespace core
}  // namespace dwa_social
