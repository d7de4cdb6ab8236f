// social_layer::InflationLayer plugin: parameters only (costmap_2d's names) around the core layer.
#include <pluginlib/class_list_macros.hpp>

#include "social_layer/core/inflation_layer.h"
#include "social_layer/ros/layer_plugin.h"
#include "social_layer/ros/parameters.h"

namespace social_layer
{
class InflationLayer : public social_layer::Layer
{
public:
  std::shared_ptr<core::Layer> coreLayer() const override { return core_; }

protected:
  void onInitialize() override
  {
    params::checkKeys(nh_, { "enabled", "inflation_radius", "cost_scaling_factor", "inflate_unknown" }, {});
    core::InflationLayerParams p;
    p.inflation_radius = params::getDouble(nh_, "inflation_radius", p.inflation_radius);
    p.cost_scaling_factor = params::getDouble(nh_, "cost_scaling_factor", p.cost_scaling_factor);
    p.inflate_unknown = params::getBool(nh_, "inflate_unknown", p.inflate_unknown);
    try
    {
      core_ = std::make_shared<core::InflationLayer>(p);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument("parameter " + nh_.getNamespace() + "/" + e.what());
    }
    core_->setEnabled(params::getBool(nh_, "enabled", true));
  }

private:
  std::shared_ptr<core::InflationLayer> core_;
};

}  // namespace social_layer

PLUGINLIB_EXPORT_CLASS(social_layer::InflationLayer, social_layer::Layer)
