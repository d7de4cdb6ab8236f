// cfg/SocialLayer.cfg (through the Config class generated from it) against core::SocialLayerParams:
// every .cfg parameter is mapped, its default is the struct's, its range is validate()'s (the .cfg
// cannot say "> 0": an open bound is given as the bound and validate() refuses only the bound itself),
// so dynamic_reconfigure never clamps a valid YAML value; toConfig / fromConfig round-trip.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "social_layer/ros/social_layer_reconfigure.h"

using social_layer::SocialLayerConfig;
using social_layer::core::SocialLayerParams;

namespace
{
struct Field
{
  std::function<double&(SocialLayerConfig&)> cfg;
  std::function<double&(SocialLayerParams&)> core;
};

#define FIELD(name, member) \
  { #name, Field{ [](SocialLayerConfig& c) -> double& { return c.name; }, [](SocialLayerParams& p) -> double& { return p.member; } } }

const std::map<std::string, Field>& fields()
{
  static const std::map<std::string, Field> f = {
    FIELD(amplitude, personal_space.amplitude),
    FIELD(cutoff, personal_space.cutoff),
    FIELD(sigma_static, personal_space.sigma_static),
    FIELD(static_speed_threshold, personal_space.static_speed_threshold),
    FIELD(velocity_scale, personal_space.velocity_scale),
    FIELD(sigma_min, personal_space.sigma_min),
    FIELD(side_ratio, personal_space.side_ratio),
    FIELD(rear_ratio, personal_space.rear_ratio),
    FIELD(body_radius, personal_space.body_radius),
    FIELD(keep_time, keep_time),
    FIELD(max_person_range, max_person_range),
    FIELD(max_person_speed, max_person_speed),
  };
  return f;
}

// Is `value` of `name` valid with the other parameters at their defaults (amplitude: with the lowest cutoff,
// the bound amplitude >= cutoff couples the two)?
bool valid(const std::string& name, double value)
{
  SocialLayerParams p;
  if (name == "amplitude")
    p.personal_space.cutoff = 1.0;
  fields().at(name).core(p) = value;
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
}  // namespace

TEST(SocialLayerCfg, EveryParameterIsMapped)
{
  for (const auto& d : SocialLayerConfig::__getParamDescriptions__())
    EXPECT_TRUE(d->name == "enabled" || d->name == "draw_moving_people" || fields().count(d->name))
        << "cfg parameter " << d->name << " not mapped";
  EXPECT_EQ(SocialLayerConfig::__getParamDescriptions__().size(), fields().size() + 2);  // + the two bools
}

TEST(SocialLayerCfg, DefaultsAreTheStructDefaults)
{
  SocialLayerConfig d = SocialLayerConfig::__getDefault__();
  SocialLayerParams p;
  EXPECT_TRUE(d.enabled);
  EXPECT_EQ(d.draw_moving_people, p.draw_moving_people);
  for (const auto& f : fields())
    EXPECT_NEAR(f.second.cfg(d), f.second.core(p), 1e-12) << f.first;
}

TEST(SocialLayerCfg, RangesAreValidatesRanges)
{
  SocialLayerConfig lo = SocialLayerConfig::__getMin__(), hi = SocialLayerConfig::__getMax__();
  for (const auto& f : fields())
  {
    const std::string& n = f.first;
    const double min = f.second.cfg(lo), max = f.second.cfg(hi);
    // Below the minimum: invalid; the minimum itself valid, or (an open bound) anything just above it.
    EXPECT_FALSE(valid(n, min - 1e-6)) << n << ": validate() accepts values below the .cfg minimum " << min;
    EXPECT_TRUE(valid(n, min) || valid(n, min + 1e-6)) << n << ": the .cfg minimum " << min << " is not validate()'s";
    if (std::isfinite(max))
    {
      EXPECT_TRUE(valid(n, max)) << n << ": the .cfg maximum " << max << " is refused";
      EXPECT_FALSE(valid(n, max + 1e-6)) << n << ": validate() accepts values above the .cfg maximum " << max;
    }
    else
    {
      EXPECT_TRUE(valid(n, 1e6)) << n << ": no .cfg maximum but validate() has one";
    }
  }
}

TEST(SocialLayerCfg, AValidValueIsNeverClamped)
{
  SocialLayerParams p;
  p.personal_space.sigma_static = 7.0;  // beyond the old .cfg maxima
  p.personal_space.velocity_scale = 0.05;
  p.keep_time = 45.0;
  p.max_person_range = 2000.0;
  p.personal_space.body_radius = 1.5;
  p.draw_moving_people = false;  // a global costmap's setting survives every reconfigure
  p.validate();
  SocialLayerConfig c = social_layer::toConfig(p, false);
  c.__clamp__();
  const SocialLayerParams back = social_layer::fromConfig(c);
  EXPECT_FALSE(c.enabled);
  EXPECT_FALSE(back.draw_moving_people);
  for (const auto& f : fields())
  {
    SocialLayerParams a = p, b = back;
    EXPECT_DOUBLE_EQ(f.second.core(b), f.second.core(a)) << f.first;
  }
}
