#include "dwa_social/core/critic_factory.h"

#include <algorithm>
#include <stdexcept>

#include "dwa_social/critics/clearance.h"
#include "dwa_social/critics/heading.h"
#include "dwa_social/critics/oscillation.h"
#include "dwa_social/critics/passing_side.h"
#include "dwa_social/critics/path_alignment.h"
#include "dwa_social/critics/predicted_social.h"
#include "dwa_social/critics/progress.h"
#include "dwa_social/critics/smoothness.h"
#include "dwa_social/critics/social_cost.h"
#include "dwa_social/critics/velocity.h"

namespace dwa_social
{
namespace core
{
namespace
{
std::string knownList()
{
  std::string s;
  for (const std::string& n : knownCritics())
    s += (s.empty() ? "" : ", ") + n;
  return s;
}

[[noreturn]] void unknown(const std::string& name)
{
  throw std::invalid_argument("parameter 'critics': unknown critic '" + name + "' (known: " + knownList() + ")");
}

// rad/s: the smoothness term's normalisation floor, one control period of angular acceleration.
double smoothnessFloor(const PlannerParams& p)
{
  return p.limits.acc_lim_theta * p.control_period;
}

// m*s: the passing term's normalisation floor, the wanted offset missed over the whole horizon.
double passingFloor(const PlannerParams& p)
{
  return p.passing_offset * p.rollout.sim_time;
}
}  // namespace

const std::vector<std::string>& knownCritics()
{
  // Appended after the paper's critics over time (predicted_social ... progress), so the rows of
  // ~critic_scores kept their order.
  static const std::vector<std::string> names = { "oscillation", "heading", "clearance", "velocity", "social",
                                                  "path", "predicted_social", "smoothness", "passing", "progress" };
  return names;
}

void validateCriticList(const std::vector<std::string>& names)
{
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    const auto& known = knownCritics();
    if (std::find(known.begin(), known.end(), names[i]) == known.end())
      unknown(names[i]);
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), names[i]) != names.begin() + i)
      throw std::invalid_argument("parameter 'critics': critic '" + names[i] + "' is listed twice");
  }
}

double criticScale(const std::string& name, const PlannerParams& p)
{
  const CriticWeights& w = p.weights;
  if (name == "oscillation")
    return 0.0;
  if (name == "heading")
    return w.heading;
  if (name == "clearance")
    return w.clearance;
  if (name == "velocity")
    return w.velocity;
  if (name == "social")
    return w.social;
  if (name == "path")
    return w.path;
  if (name == "predicted_social")
    return w.predicted_social;
  if (name == "smoothness")
    return w.smoothness;
  if (name == "passing")
    return w.passing;
  if (name == "progress")
    return w.progress;
  unknown(name);
}

std::unique_ptr<Critic> makeCritic(const std::string& name, const PlannerParams& p)
{
  const double scale = criticScale(name, p);
  if (name == "oscillation")
    return std::make_unique<critics::OscillationCritic>(p.oscillation_reset_dist, p.oscillation_reset_angle);
  if (name == "heading")
    return std::make_unique<critics::HeadingCritic>(scale, p.carrot_distance, p.carrot_line_of_sight,
                                                    p.heading_max_angle);
  if (name == "clearance")
    return std::make_unique<critics::ClearanceCritic>(scale);
  if (name == "velocity")
    return std::make_unique<critics::VelocityCritic>(scale);
  if (name == "social")
    return std::make_unique<critics::SocialCostCritic>(scale, p.social_norm_floor);
  if (name == "path")
    return std::make_unique<critics::PathAlignmentCritic>(scale, p.path_norm_floor);
  if (name == "predicted_social")
    return std::make_unique<critics::PredictedSocialCritic>(scale, p.prediction);
  if (name == "smoothness")
    return std::make_unique<critics::SmoothnessCritic>(scale, smoothnessFloor(p));
  if (name == "passing")
    return std::make_unique<critics::PassingSideCritic>(scale, p.passing_offset, passingFloor(p), p.prediction);
  return std::make_unique<critics::ProgressCritic>(scale, p.progress_norm_floor);  // "progress" (criticScale checked)
}

void configureCritic(Critic& critic, const PlannerParams& p)
{
  const std::string& name = critic.name();
  critic.setWeight(criticScale(name, p));
  if (name == "oscillation")
    static_cast<critics::OscillationCritic&>(critic).setResets(p.oscillation_reset_dist, p.oscillation_reset_angle);
  else if (name == "heading")
  {
    static_cast<critics::HeadingCritic&>(critic).setCarrotDistance(p.carrot_distance);
    static_cast<critics::HeadingCritic&>(critic).setLineOfSight(p.carrot_line_of_sight);
    static_cast<critics::HeadingCritic&>(critic).setMaxAngle(p.heading_max_angle);
  }
  else if (name == "social")
    static_cast<critics::SocialCostCritic&>(critic).setNormalisationFloor(p.social_norm_floor);
  else if (name == "path")
    static_cast<critics::PathAlignmentCritic&>(critic).setNormalisationFloor(p.path_norm_floor);
  else if (name == "predicted_social")
    static_cast<critics::PredictedSocialCritic&>(critic).setParams(p.prediction);
  else if (name == "smoothness")
    static_cast<critics::SmoothnessCritic&>(critic).setNormalisationFloor(smoothnessFloor(p));
  else if (name == "passing")
    static_cast<critics::PassingSideCritic&>(critic).setParams(p.passing_offset, passingFloor(p), p.prediction);
  else if (name == "progress")
    static_cast<critics::ProgressCritic&>(critic).setNormalisationFloor(p.progress_norm_floor);
}

}  // namespace core
}  // namespace dwa_social
