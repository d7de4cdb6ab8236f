// config/navigator.yaml's top-level (navigator) keys equal NavigatorParams' defaults, so the YAML
// documents the real defaults, and the struct's defaults validate.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <string>

#include "dwa_social/ros/parameters.h"

namespace
{
using dwa_social::ros_glue::NavigatorParams;

// Column-0 "key: scalar" lines of the YAML (comments and nested blocks skipped).
std::map<std::string, std::string> topLevel(const std::string& path)
{
  std::ifstream in(path);
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#' || line[0] == ' ')
      continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos)
      continue;
    std::string value = line.substr(colon + 1);
    const auto hash = value.find('#');
    if (hash != std::string::npos)
      value = value.substr(0, hash);
    value.erase(0, value.find_first_not_of(' '));
    value.erase(value.find_last_not_of(' ') + 1);
    if (!value.empty())
      out[line.substr(0, colon)] = value;
  }
  return out;
}
}  // namespace

TEST(NavigatorParams, TheYamlStatesTheStructDefaults)
{
  const auto yaml = topLevel(std::string(DWA_SOCIAL_CONFIG_DIR) + "/navigator.yaml");
  const NavigatorParams d;
  const std::map<std::string, double> numbers = {
    { "controller_frequency", d.controller_frequency },
    { "smoothing_frequency", d.smoothing_frequency },
    { "planner_frequency", d.planner_frequency },
    { "odom_timeout", d.odom_timeout },
    { "scan_timeout", d.scan_timeout },
    { "costmap_timeout", d.costmap_timeout },
    { "controller_patience", d.controller_patience },
    { "planner_patience", d.planner_patience },
    { "people_timeout", d.people_timeout },
    { "people_watchdog_timeout", d.people_watchdog_timeout },
    { "replan_hysteresis", d.replan_hysteresis },
    { "blocked_goal_radius", d.blocked_goal_radius },
    { "people_blocked_patience", d.people_blocked_patience },
    { "make_room_after", d.make_room_after },
    { "make_room_distance", d.make_room_distance },
  };
  for (const auto& kv : numbers)
  {
    ASSERT_TRUE(yaml.count(kv.first)) << "navigator.yaml lacks " << kv.first;
    EXPECT_DOUBLE_EQ(std::strtod(yaml.at(kv.first).c_str(), nullptr), kv.second) << kv.first;
  }
  ASSERT_TRUE(yaml.count("publish_candidates"));
  EXPECT_EQ(yaml.at("publish_candidates"), d.publish_candidates ? "true" : "false");
  ASSERT_TRUE(yaml.count("people_topic"));
  EXPECT_EQ(yaml.at("people_topic"), d.people_topic);
  EXPECT_EQ(yaml.size(), numbers.size() + 2) << "navigator.yaml has top-level keys this test does not know";
  EXPECT_NO_THROW(d.validate());
}

TEST(NavigatorParams, SmoothingFrequencyMustBeAWholeMultipleOfTheControllerFrequency)
{
  NavigatorParams p;
  p.smoothing_frequency = 15.0;
  try
  {
    p.validate();
    FAIL() << "accepted smoothing_frequency 15 with controller_frequency 10";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("smoothing_frequency"), std::string::npos) << e.what();
  }
  p.smoothing_frequency = 10.0;  // hold each command
  EXPECT_NO_THROW(p.validate());
  p.controller_frequency = 5.0;
  p.smoothing_frequency = 50.0;
  EXPECT_NO_THROW(p.validate());
}

TEST(NavigatorParams, MakeRoomParametersAreValidatedByName)
{
  NavigatorParams p;
  p.make_room_after = -1.0;
  try
  {
    p.validate();
    FAIL() << "accepted make_room_after -1";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("make_room_after"), std::string::npos) << e.what();
  }
  p = NavigatorParams();
  p.make_room_distance = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.make_room_distance = 2.5;
  p.make_room_after = 0.0;  // never
  EXPECT_NO_THROW(p.validate());
}
