#include "dwa_social/core/scorer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace dwa_social
{
namespace core
{
std::string Rejection::describe() const
{
  std::ostringstream s;
  s << critic << ": " << reason;
  if (value != 0.0)
    s << " (" << value << ")";
  return s.str();
}

void ScoreTable::reset(std::size_t candidates, std::size_t critics)
{
  critics_ = critics;
  rejected_.assign(candidates, 0);
  rejections_.assign(candidates, Rejection());
  raw_.assign(candidates * critics, 0.0);
  norm_.assign(candidates * critics, 0.0);
  contrib_.assign(candidates * critics, 0.0);
  total_.assign(candidates, -std::numeric_limits<double>::infinity());
  best_ = -1;
}

int ScoreTable::runnerUp(int chosen) const
{
  if (chosen < 0)
    return -1;
  int second = -1;
  for (std::size_t i = 0; i < rejected_.size(); ++i)
  {
    if (rejected_[i] || static_cast<int>(i) == chosen || !std::isfinite(total_[i]))
      continue;
    if (second < 0 || total_[i] > total_[static_cast<std::size_t>(second)])
      second = static_cast<int>(i);
  }
  return second;
}

void ScoreTable::reject(std::size_t i, const Rejection& r)
{
  rejected_[i] = 1;
  rejections_[i] = r;
}

std::size_t ScoreTable::admissibleCount() const
{
  return static_cast<std::size_t>(std::count(rejected_.begin(), rejected_.end(), 0));
}

void Scorer::addCritic(std::unique_ptr<Critic> critic)
{
  critics_.push_back(std::move(critic));
}

Critic* Scorer::find(const std::string& name)
{
  for (auto& c : critics_)
    if (c->name() == name)
      return c.get();
  return nullptr;
}

void Scorer::prepare(const CriticContext& ctx)
{
  for (auto& c : critics_)
    c->prepare(ctx);
}

void Scorer::scoreCandidate(std::size_t i, const Trajectory& traj, const FootprintStats& stats,
                            ScoreTable& table) const
{
  for (std::size_t c = 0; c < critics_.size(); ++c)
  {
    const CriticScore s = critics_[c]->score(traj, stats);
    if (!s.ok)
    {
      table.reject(i, Rejection{ critics_[c]->name().c_str(), s.reason, s.detail });
      return;
    }
    table.raw(i, c) = s.raw;
  }
}

void Scorer::finalise(ScoreTable& table) const
{
  const std::size_t n = table.candidates(), k = critics_.size();
  for (std::size_t c = 0; c < k; ++c)
  {
    double scale = critics_[c]->normalisationFloor();
    for (std::size_t i = 0; i < n; ++i)
      if (!table.rejected(i))
        scale = std::max(scale, std::fabs(table.raw(i, c)));
    const double sign = critics_[c]->isCost() ? -1.0 : 1.0;
    const double weight = critics_[c]->weight();
    for (std::size_t i = 0; i < n; ++i)
    {
      if (table.rejected(i))
        continue;
      const double norm = scale > 0.0 ? table.raw(i, c) / scale : 0.0;
      table.norm_[i * k + c] = norm;
      table.contrib_[i * k + c] = sign * weight * norm;
    }
  }
  double best = -std::numeric_limits<double>::infinity();
  table.best_ = -1;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (table.rejected(i))
      continue;
    double g = 0.0;
    for (std::size_t c = 0; c < k; ++c)
      g += table.contrib_[i * k + c];
    table.total_[i] = g;
    if (g > best)
    {
      best = g;
      table.best_ = static_cast<int>(i);
    }
  }
}

void Scorer::onCommand(const Pose2& pose, double v, double w)
{
  for (auto& c : critics_)
    c->onCommand(pose, v, w);
}

void Scorer::reset()
{
  for (auto& c : critics_)
    c->reset();
}

}  // namespace core
}  // namespace dwa_social
