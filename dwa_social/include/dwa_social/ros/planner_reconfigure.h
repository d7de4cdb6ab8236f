// dynamic_reconfigure of the DWA (cfg/DWASocial.cfg), shared by the navigator and the nav_core adapter.
// The server starts from the planner's loaded parameters (toConfig), so a valid YAML value is never
// replaced by a .cfg default nor clamped (the .cfg ranges are validate()'s); each change goes through
// applyReconfigure and Planner::setParams under the host's planner mutex, a refused one is logged and
// the planner keeps its parameters.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>

#include "dwa_social/DWASocialConfig.h"
#include "dwa_social/core/planner.h"

namespace dwa_social
{
namespace ros_glue
{
class PlannerReconfigure
{
public:
  //! Serves under `nh` for `planner`, which `mutex` guards; `host` names the log lines.
  PlannerReconfigure(const ros::NodeHandle& nh, core::Planner& planner, std::mutex& mutex, std::string host);

private:
  void apply(const dwa_social::DWASocialConfig& config);

  core::Planner& planner_;
  std::mutex& mutex_;
  std::string host_;
  std::unique_ptr<dynamic_reconfigure::Server<dwa_social::DWASocialConfig>> server_;
};

}  // namespace ros_glue
}  // namespace dwa_social
