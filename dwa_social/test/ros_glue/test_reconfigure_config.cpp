// cfg/DWASocial.cfg (through the DWASocialConfig class generated from it) against core::PlannerParams:
// every .cfg parameter is mapped, its default is the struct's, its range is validate()'s (an open
// bound "> 0" is given as 0, "no maximum" as none), so dynamic_reconfigure never clamps a valid YAML
// value at start-up; toConfig / applyReconfigure round-trip.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

#include "dwa_social/ros/parameters.h"

using dwa_social::DWASocialConfig;
using dwa_social::core::PlannerParams;

namespace
{
struct Field
{
  std::function<double(const DWASocialConfig&)> get;
  std::function<void(DWASocialConfig&, double)> set_cfg;
  std::function<void(PlannerParams&, double)> set;
  std::function<double(const PlannerParams&)> core;
};

#define DFIELD(name, member)                                                            \
  {                                                                                     \
    #name, Field                                                                        \
    {                                                                                   \
      [](const DWASocialConfig& c) { return static_cast<double>(c.name); },             \
          [](DWASocialConfig& c, double v) { c.name = static_cast<decltype(c.name)>(v); }, \
          [](PlannerParams& p, double v) { p.member = static_cast<decltype(p.member)>(v); }, \
          [](const PlannerParams& p) { return static_cast<double>(p.member); }          \
    }                                                                                   \
  }

const std::map<std::string, Field>& fields()
{
  static const std::map<std::string, Field> f = {
    DFIELD(heading_weight, weights.heading),
    DFIELD(clearance_weight, weights.clearance),
    DFIELD(velocity_weight, weights.velocity),
    DFIELD(social_weight, weights.social),
    DFIELD(path_weight, weights.path),
    DFIELD(predicted_social_weight, weights.predicted_social),
    DFIELD(smoothness_weight, weights.smoothness),
    DFIELD(passing_weight, weights.passing),
    DFIELD(max_vel_x, limits.max_vel_x),
    DFIELD(max_vel_theta, limits.max_vel_theta),
    DFIELD(sim_time, rollout.sim_time),
    DFIELD(vx_samples, vx_samples),
    DFIELD(vth_samples, vth_samples),
  };
  return f;
}

bool valid(const std::string& name, double value)
{
  PlannerParams p;
  fields().at(name).set(p, value);
  try
  {
    p.validate();
    return true;
  }
  catch (const std::invalid_argument&)
  {
    return false;
  }
}

bool isInt(const std::string& name)
{
  return name == "vx_samples" || name == "vth_samples";
}
}  // namespace

TEST(DWASocialCfg, EveryParameterIsMapped)
{
  for (const auto& d : DWASocialConfig::__getParamDescriptions__())
    EXPECT_TRUE(fields().count(d->name)) << "cfg parameter " << d->name << " not mapped";
  EXPECT_EQ(DWASocialConfig::__getParamDescriptions__().size(), fields().size());
}

TEST(DWASocialCfg, DefaultsAreTheStructDefaults)
{
  const DWASocialConfig d = DWASocialConfig::__getDefault__();
  const PlannerParams p;
  for (const auto& f : fields())
    EXPECT_DOUBLE_EQ(f.second.get(d), f.second.core(p)) << f.first;
}

TEST(DWASocialCfg, RangesAreValidatesRanges)
{
  const DWASocialConfig lo = DWASocialConfig::__getMin__(), hi = DWASocialConfig::__getMax__();
  for (const auto& f : fields())
  {
    const std::string& n = f.first;
    const double step = isInt(n) ? 1.0 : 1e-6;
    const double min = f.second.get(lo), max = f.second.get(hi);
    EXPECT_FALSE(valid(n, min - step)) << n << ": validate() accepts values below the .cfg minimum " << min;
    EXPECT_TRUE(valid(n, min) || valid(n, min + step)) << n << ": the .cfg minimum " << min << " is not validate()'s";
    if (std::isfinite(max) && !(isInt(n) && max >= 0x7FFFFFFF))
    {
      EXPECT_TRUE(valid(n, max)) << n << ": the .cfg maximum " << max << " is refused";
      EXPECT_FALSE(valid(n, max + step)) << n << ": validate() accepts values above the .cfg maximum " << max;
    }
    else
    {
      EXPECT_TRUE(valid(n, 1e6)) << n << ": no .cfg maximum but validate() has one";
    }
  }
}

TEST(DWASocialCfg, AValidYamlValueIsNeverClampedNorReplaced)
{
  PlannerParams p;
  p.rollout.sim_time = 25.0;  // the drifts: .cfg allowed 0.2-10 s and 1-100 samples
  p.vx_samples = 500;
  p.vth_samples = 900;
  p.weights.social = 250.0;
  p.limits.max_vel_x = 4.0;
  p.limits.max_vel_theta = 0.005;
  p.validate();
  DWASocialConfig c = dwa_social::ros_glue::toConfig(p);
  c.__clamp__();
  const PlannerParams back = dwa_social::ros_glue::applyReconfigure(PlannerParams(), c);
  for (const auto& f : fields())
    EXPECT_DOUBLE_EQ(f.second.core(back), f.second.core(p)) << f.first;
}
