#include "dwa_social/ros/planner_reconfigure.h"

#include <stdexcept>

#include "dwa_social/ros/parameters.h"

namespace dwa_social
{
namespace ros_glue
{
PlannerReconfigure::PlannerReconfigure(const ros::NodeHandle& nh, core::Planner& planner, std::mutex& mutex,
                                       std::string host)
  : planner_(planner), mutex_(mutex), host_(std::move(host))
{
  server_ = std::make_unique<dynamic_reconfigure::Server<dwa_social::DWASocialConfig>>(nh);
  dwa_social::DWASocialConfig initial;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    initial = toConfig(planner_.params());
  }
  server_->updateConfig(initial);
  server_->setCallback([this](dwa_social::DWASocialConfig& c, uint32_t) { apply(c); });
}

void PlannerReconfigure::apply(const dwa_social::DWASocialConfig& config)
{
  std::lock_guard<std::mutex> lock(mutex_);
  try
  {
    planner_.setParams(applyReconfigure(planner_.params(), config));
  }
  catch (const std::invalid_argument& e)
  {
    ROS_ERROR("%s: dynamic_reconfigure refused, keeping the previous parameters: %s", host_.c_str(), e.what());
  }
}

}  // namespace ros_glue
}  // namespace dwa_social
