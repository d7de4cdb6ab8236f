// The documented YAML (config/social_layer.yaml) and the core defaults agree, key by key.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "social_layer/core/social_layer.h"

#ifndef SOCIAL_NAV_CONFIG_DIR
#error "SOCIAL_NAV_CONFIG_DIR must point at the workspace's config/ directory"
#endif

namespace
{
// Flat "key: value" pairs of a YAML file (comments and nested keys ignored): enough for this file.
std::map<std::string, std::string> readFlatYaml(const std::string& path)
{
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(in, line))
  {
    const auto hash = line.find('#');
    if (hash != std::string::npos)
      line = line.substr(0, hash);
    const auto colon = line.find(':');
    if (colon == std::string::npos || line.empty() || line[0] == ' ')
      continue;
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t\r") + 1);
    out[line.substr(0, colon)] = value;
  }
  return out;
}
}  // namespace

TEST(ConfigDefaults, SocialLayerYamlMatchesCoreDefaults)
{
  const auto yaml = readFlatYaml(std::string(SOCIAL_NAV_CONFIG_DIR) + "/social_layer.yaml");
  const social_layer::core::SocialLayerParams d;
  const std::map<std::string, double> expected = {
    { "keep_time", d.keep_time },
    { "max_person_range", d.max_person_range },
    { "max_person_speed", d.max_person_speed },
    { "amplitude", d.personal_space.amplitude },
    { "cutoff", d.personal_space.cutoff },
    { "sigma_static", d.personal_space.sigma_static },
    { "static_speed_threshold", d.personal_space.static_speed_threshold },
    { "velocity_scale", d.personal_space.velocity_scale },
    { "sigma_min", d.personal_space.sigma_min },
    { "side_ratio", d.personal_space.side_ratio },
    { "rear_ratio", d.personal_space.rear_ratio },
    { "body_radius", d.personal_space.body_radius },
  };
  ASSERT_TRUE(yaml.count("draw_moving_people"));
  EXPECT_EQ(yaml.at("draw_moving_people"), d.draw_moving_people ? "true" : "false");
  for (const auto& kv : expected)
  {
    ASSERT_TRUE(yaml.count(kv.first)) << kv.first << " is not documented in config/social_layer.yaml";
    EXPECT_NEAR(std::stod(yaml.at(kv.first)), kv.second, 1e-9) << kv.first;
  }
  for (const auto& kv : yaml)
    EXPECT_TRUE(expected.count(kv.first) || kv.first == "enabled" || kv.first == "people_topic" ||
                kv.first == "draw_moving_people")
        << "config/social_layer.yaml has a key the layer does not know: " << kv.first;
}
