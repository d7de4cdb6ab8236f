// pluginlib base class of the layers the project's costmap host loads: `social_layer::Layer`.
// A plugin is ROS glue only: it reads its parameters, subscribes to its inputs, looks up TF, and
// pushes the converted data into the ROS-free core layer it owns (social_layer/core/), which the
// layered costmap runs.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include "social_layer/core/layer.h"
#include "social_layer/core/layered_costmap.h"

namespace social_layer
{
//! What a layer plugin gets from its host.
struct LayerContext
{
  ros::NodeHandle costmap_nh;  // the costmap's namespace; the layer's is costmap_nh/<name>
  tf2_ros::Buffer* tf = nullptr;
  core::LayeredCostmap* layered_costmap = nullptr;
  std::mutex* costmap_mutex = nullptr;  // held by the host while it updates
  std::string global_frame;
  std::string robot_base_frame;
  double transform_tolerance = 0.3;  // s
};

class Layer
{
public:
  virtual ~Layer() = default;

  //! Read parameters and subscribe. @throws std::invalid_argument naming a bad parameter.
  void initialize(const std::string& name, const LayerContext& context)
  {
    name_ = name;
    context_ = context;
    nh_ = ros::NodeHandle(context.costmap_nh, name);
    onInitialize();
    coreLayer()->setName(name);
  }

  //! The core layer that does the work (added to the layered costmap by the host).
  virtual std::shared_ptr<core::Layer> coreLayer() const = 0;
  //! Called by the host (holding the costmap mutex) before each update cycle, at ROS time `now`.
  virtual void beforeUpdate(double /*now*/) {}

  const std::string& name() const { return name_; }

protected:
  virtual void onInitialize() = 0;

  std::string name_;
  LayerContext context_;
  ros::NodeHandle nh_;
};

}  // namespace social_layer
