// The objective G = alpha heading + beta dist + gamma velocity - delta social (- epsilon path) over the
// candidate set: raw critic values are collected per trajectory, each critic is normalised over the
// admissible candidates (critic.h), and the weighted sum picks the best. Rejections keep the rejecting
// critic's name and reason; the per-critic breakdown of every candidate is kept for publishing.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "dwa_social/core/critic.h"

namespace dwa_social
{
namespace core
{
//! Why a trajectory is out. `critic` names the critic (or "footprint" / "admissible_velocities").
struct Rejection
{
  const char* critic = "";
  const char* reason = "";
  double value = 0.0;  // the number behind the reason (e.g. distance to the collision, m)
  std::string describe() const;
};

//! Scores of one cycle's candidates; row i belongs to candidate i, column c to critic c.
class ScoreTable
{
public:
  void reset(std::size_t candidates, std::size_t critics);
  std::size_t candidates() const { return rejected_.size(); }
  std::size_t critics() const { return critics_; }

  void reject(std::size_t i, const Rejection& r);
  bool rejected(std::size_t i) const { return rejected_[i] != 0; }
  const Rejection& rejection(std::size_t i) const { return rejections_[i]; }
  double& raw(std::size_t i, std::size_t c) { return raw_[i * critics_ + c]; }
  double raw(std::size_t i, std::size_t c) const { return raw_[i * critics_ + c]; }
  double normalised(std::size_t i, std::size_t c) const { return norm_[i * critics_ + c]; }
  //! Weighted, signed contribution of critic c to G of candidate i.
  double contribution(std::size_t i, std::size_t c) const { return contrib_[i * critics_ + c]; }
  double total(std::size_t i) const { return total_[i]; }
  //! Best admissible candidate, or -1 when every candidate was rejected.
  int best() const { return best_; }
  //! The best admissible candidate other than `chosen` (the trajectory the chosen one beat), or -1
  //! when there is none (or nothing was chosen).
  int runnerUp(int chosen) const;
  std::size_t admissibleCount() const;

private:
  friend class Scorer;
  friend class Planner;  // marks the in-place rotation as chosen
  std::size_t critics_ = 0;
  std::vector<char> rejected_;
  std::vector<Rejection> rejections_;
  std::vector<double> raw_, norm_, contrib_, total_;
  int best_ = -1;
};

class Scorer
{
public:
  void addCritic(std::unique_ptr<Critic> critic);
  std::size_t size() const { return critics_.size(); }
  Critic& critic(std::size_t c) { return *critics_[c]; }
  const Critic& critic(std::size_t c) const { return *critics_[c]; }
  //! nullptr when no critic has that name.
  Critic* find(const std::string& name);

  void prepare(const CriticContext& ctx);
  //! Raw values of every critic for candidate i, or its rejection by the first critic that refuses.
  void scoreCandidate(std::size_t i, const Trajectory& traj, const FootprintStats& stats, ScoreTable& table) const;
  //! Normalise over the admissible candidates, weight, sum and pick the best (ties: the first).
  void finalise(ScoreTable& table) const;
  void onCommand(const Pose2& pose, double v, double w);
  void reset();

private:
  std::vector<std::unique_ptr<Critic>> critics_;
};

}  // namespace core
}  // namespace dwa_social
