// dynamic_reconfigure of a social layer (cfg/SocialLayer.cfg), shared by the project's plugin and the
// costmap_2d adapter: the server starts from the parameters the layer loaded (so a valid YAML value is
// never replaced by a .cfg default nor clamped), and every change is handed to `apply` as validated-later
// core parameters; an std::invalid_argument from `apply` refuses the change (logged, the layer keeps its
// parameters).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <boost/thread/recursive_mutex.hpp>
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>

#include "social_layer/SocialLayerConfig.h"
#include "social_layer/core/social_layer.h"

namespace social_layer
{
SocialLayerConfig toConfig(const core::SocialLayerParams& params, bool enabled);
core::SocialLayerParams fromConfig(const SocialLayerConfig& config);

class SocialLayerReconfigure
{
public:
  using Apply = std::function<void(const core::SocialLayerParams& params, bool enabled)>;
  //! Serves SocialLayer.cfg under `nh`, starting from (`initial`, `enabled`); `host` names the log lines.
  SocialLayerReconfigure(const ros::NodeHandle& nh, const core::SocialLayerParams& initial, bool enabled,
                         std::string host, Apply apply);

private:
  std::string host_;
  Apply apply_;
  boost::recursive_mutex mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<SocialLayerConfig>> server_;
};

}  // namespace social_layer
