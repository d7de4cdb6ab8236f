// The layered costmap host (see costmap_host.h).
#include "social_layer/ros/costmap_host.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <geometry_msgs/PolygonStamped.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include "social_layer/core/obstacle_layer.h"
#include "social_layer/core/occupancy_translation.h"
#include "social_layer/ros/parameters.h"

namespace social_layer
{
namespace
{
// costmap_2d parameters that are accepted (one warning) but have no effect here.
const std::set<std::string> kIgnoredCostmap2dKeys = { "static_map", "map_type", "publish_voxel_map",
                                                       "max_obstacle_height", "origin_z", "z_resolution",
                                                       "z_voxels", "unknown_threshold", "mark_threshold",
                                                       "footprint_topic", "obstacle_range", "raytrace_range" };

void requireParam(bool ok, const ros::NodeHandle& nh, const std::string& key, const std::string& what)
{
  if (!ok)
    throw std::invalid_argument("parameter " + params::fullName(nh, key) + " " + what);
}

std::string footprintFromParam(const ros::NodeHandle& nh)
{
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam("footprint", v))
    return "";
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString)
    return static_cast<std::string>(v);
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray)
    throw std::invalid_argument("parameter " + params::fullName(nh, "footprint") +
                                " must be a list [[x, y], ...] or such a string");
  std::ostringstream os;
  os << "[";
  for (int i = 0; i < v.size(); ++i)
  {
    if (v[i].getType() != XmlRpc::XmlRpcValue::TypeArray || v[i].size() != 2)
      throw std::invalid_argument("parameter " + params::fullName(nh, "footprint") + " point " +
                                  std::to_string(i) + " is not [x, y]");
    os << (i ? ", [" : "[");
    for (int k = 0; k < 2; ++k)
    {
      const auto& c = v[i][k];
      double d;
      if (c.getType() == XmlRpc::XmlRpcValue::TypeDouble)
        d = static_cast<double>(const_cast<XmlRpc::XmlRpcValue&>(c));
      else if (c.getType() == XmlRpc::XmlRpcValue::TypeInt)
        d = static_cast<int>(const_cast<XmlRpc::XmlRpcValue&>(c));
      else
        throw std::invalid_argument("parameter " + params::fullName(nh, "footprint") + " has a non-number");
      os << (k ? ", " : "") << d;
    }
    os << "]";
  }
  os << "]";
  return os.str();
}
}  // namespace

CostmapHost::CostmapHost(const std::string& name, ros::NodeHandle nh, tf2_ros::Buffer& tf)
  : name_(name), nh_(nh), tf_(tf), loader_("social_layer", "social_layer::Layer")
{
  loadParams();
  layered_ = std::make_unique<core::LayeredCostmap>(params_.rolling_window, params_.track_unknown_space);
  const unsigned sx = static_cast<unsigned>(std::lround(params_.width / params_.resolution));
  const unsigned sy = static_cast<unsigned>(std::lround(params_.height / params_.resolution));
  layered_->resizeMap(sx, sy, params_.resolution, params_.origin_x, params_.origin_y);

  core::Footprint fp;
  try
  {
    fp = core::makeRobotFootprint(params_.footprint, params_.robot_radius, params_.footprint_padding);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument("parameter " + params::fullName(nh_, params_.footprint.empty() ? "robot_radius" : "footprint") +
                                ": " + e.what());
  }
  layered_->setFootprint(fp);
  loadPlugins();

  costmap_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("costmap", 1, true);
  updates_pub_ = nh_.advertise<map_msgs::OccupancyGridUpdate>("costmap_updates", 10);
  footprint_pub_ = nh_.advertise<geometry_msgs::PolygonStamped>("footprint", 1);
}

CostmapHost::~CostmapHost()
{
  stop();
  // Layers must go before the class loader that created them.
  layered_.reset();
  plugins_.clear();
}

void CostmapHost::loadParams()
{
  using namespace params;
  CostmapHostParams& p = params_;
  p.global_frame = getString(nh_, "global_frame", p.global_frame);
  p.robot_base_frame = getString(nh_, "robot_base_frame", p.robot_base_frame);
  p.transform_tolerance = getDouble(nh_, "transform_tolerance", p.transform_tolerance);
  p.update_frequency = getDouble(nh_, "update_frequency", p.update_frequency);
  p.publish_frequency = getDouble(nh_, "publish_frequency", p.publish_frequency);
  p.width = getDouble(nh_, "width", p.width);
  p.height = getDouble(nh_, "height", p.height);
  p.resolution = getDouble(nh_, "resolution", p.resolution);
  p.origin_x = getDouble(nh_, "origin_x", p.origin_x);
  p.origin_y = getDouble(nh_, "origin_y", p.origin_y);
  p.rolling_window = getBool(nh_, "rolling_window", p.rolling_window);
  p.track_unknown_space = getBool(nh_, "track_unknown_space", p.track_unknown_space);
  p.always_send_full_costmap = getBool(nh_, "always_send_full_costmap", p.always_send_full_costmap);
  p.footprint_padding = getDouble(nh_, "footprint_padding", p.footprint_padding);
  p.robot_radius = getDouble(nh_, "robot_radius", p.robot_radius);
  p.footprint = footprintFromParam(nh_);

  requireParam(!p.global_frame.empty(), nh_, "global_frame", "must not be empty");
  requireParam(!p.robot_base_frame.empty(), nh_, "robot_base_frame", "must not be empty");
  requireParam(p.transform_tolerance > 0.0, nh_, "transform_tolerance", "must be > 0 s");
  requireParam(p.update_frequency >= 0.0, nh_, "update_frequency", "must be >= 0 Hz");
  requireParam(p.publish_frequency >= 0.0, nh_, "publish_frequency", "must be >= 0 Hz");
  requireParam(p.resolution > 0.0 && std::isfinite(p.resolution), nh_, "resolution", "must be > 0 m/cell");
  requireParam(p.width > 0.0 && std::isfinite(p.width), nh_, "width", "must be > 0 m");
  requireParam(p.height > 0.0 && std::isfinite(p.height), nh_, "height", "must be > 0 m");
  requireParam(p.width / p.resolution < 20000 && p.height / p.resolution < 20000, nh_, "resolution",
               "gives more than 20000 cells per side");
  requireParam(std::isfinite(p.origin_x) && std::isfinite(p.origin_y), nh_, "origin_x", "must be finite");
  requireParam(p.footprint_padding >= 0.0, nh_, "footprint_padding", "must be >= 0 m");

  std::set<std::string> known = { "global_frame", "robot_base_frame", "transform_tolerance", "update_frequency",
                                  "publish_frequency", "width", "height", "resolution", "origin_x", "origin_y",
                                  "rolling_window", "track_unknown_space", "always_send_full_costmap",
                                  "footprint_padding", "robot_radius", "footprint", "plugins" };
  XmlRpc::XmlRpcValue plugins;
  if (nh_.getParam("plugins", plugins))
  {
    requireParam(plugins.getType() == XmlRpc::XmlRpcValue::TypeArray, nh_, "plugins",
                 "must be a list of {name: ..., type: ...}");
    std::map<std::string, int> names;  // layer name -> entry index
    for (int i = 0; i < plugins.size(); ++i)
    {
      requireParam(plugins[i].getType() == XmlRpc::XmlRpcValue::TypeStruct && plugins[i].hasMember("name") &&
                       plugins[i].hasMember("type") &&
                       plugins[i]["name"].getType() == XmlRpc::XmlRpcValue::TypeString &&
                       plugins[i]["type"].getType() == XmlRpc::XmlRpcValue::TypeString,
                   nh_, "plugins", "entry " + std::to_string(i) + " needs a name and a type (strings)");
      const std::string name = static_cast<std::string>(plugins[i]["name"]);
      requireParam(!name.empty(), nh_, "plugins", "entry " + std::to_string(i) + " has an empty name");
      // Two layers of one name would share one parameter namespace (and one dynamic_reconfigure server).
      const auto dup = names.emplace(name, i);
      requireParam(dup.second, nh_, "plugins",
                   "has the layer name '" + name + "' twice (entries " + std::to_string(dup.first->second) + " and " +
                       std::to_string(i) + "); every layer needs its own name");
      known.insert(name);
    }
  }
  checkKeys(nh_, known, kIgnoredCostmap2dKeys);
}

void CostmapHost::loadPlugins()
{
  XmlRpc::XmlRpcValue plugins;
  if (!nh_.getParam("plugins", plugins))
  {
    ROS_WARN("%s: no plugins configured (%s); the costmap stays empty", name_.c_str(),
             params::fullName(nh_, "plugins").c_str());
    return;
  }
  LayerContext ctx;
  ctx.costmap_nh = nh_;
  ctx.tf = &tf_;
  ctx.layered_costmap = layered_.get();
  ctx.costmap_mutex = &mutex_;
  ctx.global_frame = params_.global_frame;
  ctx.robot_base_frame = params_.robot_base_frame;
  ctx.transform_tolerance = params_.transform_tolerance;
  for (int i = 0; i < plugins.size(); ++i)
  {
    const std::string pname = static_cast<std::string>(plugins[i]["name"]);
    const std::string ptype = static_cast<std::string>(plugins[i]["type"]);
    boost::shared_ptr<social_layer::Layer> plugin;
    try
    {
      plugin = loader_.createInstance(ptype);
    }
    catch (const pluginlib::PluginlibException& e)
    {
      throw std::runtime_error(name_ + ": cannot load layer '" + pname + "' of type '" + ptype + "': " + e.what());
    }
    plugin->initialize(pname, ctx);  // may throw std::invalid_argument naming a parameter
    layered_->addLayer(plugin->coreLayer());
    plugins_.push_back(plugin);
    ROS_INFO("%s: loaded layer %s (%s)", name_.c_str(), pname.c_str(), ptype.c_str());
  }
}

void CostmapHost::start()
{
  if (params_.update_frequency > 0.0)
    update_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.update_frequency), [this](const ros::TimerEvent&) {
      updateOnce();
    });
  if (params_.publish_frequency > 0.0)
    publish_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.publish_frequency),
                                     [this](const ros::TimerEvent&) { publishOnce(); });
}

void CostmapHost::stop()
{
  update_timer_.stop();
  publish_timer_.stop();
}

bool CostmapHost::getRobotPose(geometry_msgs::PoseStamped& pose) const
{
  geometry_msgs::TransformStamped t;
  try
  {
    t = tf_.lookupTransform(params_.global_frame, params_.robot_base_frame, ros::Time(0));
  }
  catch (const tf2::TransformException& e)
  {
    // Throttled per host and kind: the navigator's two hosts must not hide each other's warnings.
    if (problems_.count("no_transform", ros::WallTime::now().toSec()).due)
      ROS_WARN("%s: waiting for the transform %s -> %s: %s", name_.c_str(), params_.global_frame.c_str(),
               params_.robot_base_frame.c_str(), e.what());
    return false;
  }
  // A zero stamp is a static transform (/tf_static, e.g. a fixed map -> base_link or robot_state_publisher's
  // fixed joints): valid at every time, so no age check, as costmap_2d's Costmap2DROS::getRobotPose.
  const double age = t.header.stamp.isZero() ? 0.0 : (ros::Time::now() - t.header.stamp).toSec();
  if (age > params_.transform_tolerance)
  {
    const auto r = problems_.count("old_transform", ros::WallTime::now().toSec());
    if (r.due)
      ROS_WARN("%s: the transform %s -> %s is %.2f s old (transform_tolerance %.2f s; %zu such lookups)", name_.c_str(),
               params_.global_frame.c_str(), params_.robot_base_frame.c_str(), age, params_.transform_tolerance,
               r.total);
    return false;
  }
  pose.header = t.header;
  pose.pose.position.x = t.transform.translation.x;
  pose.pose.position.y = t.transform.translation.y;
  pose.pose.position.z = t.transform.translation.z;
  pose.pose.orientation = t.transform.rotation;
  return true;
}

bool CostmapHost::updateOnce()
{
  const double t_now = ros::Time::now().toSec();
  if (last_update_time_ > 0.0 && t_now < last_update_time_ - 1.0)
  {
    // A bag loop or a restarted simulator: transforms and observations from the "future" are invalid.
    ROS_WARN("%s: time jumped backwards by %.1f s; clearing TF and resetting all layers", name_.c_str(),
             last_update_time_ - t_now);
    tf_.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    layered_->reset();
    last_update_time_ = 0.0;
    newest_observation_stamp_ = -1.0;
  }
  geometry_msgs::PoseStamped pose;
  if (!getRobotPose(pose))
    return false;
  const double yaw = tf2::getYaw(pose.pose.orientation);
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = ros::Time::now().toSec();
  for (auto& plugin : plugins_)
    plugin->beforeUpdate(now);
  layered_->updateMap(pose.pose.position.x, pose.pose.position.y, yaw);
  double newest = -1.0;
  for (const auto& layer : layered_->layers())
    if (const auto obstacles = std::dynamic_pointer_cast<core::ObstacleLayer>(layer))
      newest = std::max(newest, obstacles->newestIncorporatedStamp());
  newest_observation_stamp_ = newest;
  const core::CellWindow& w = layered_->lastUpdatedWindow();
  if (!w.empty())
  {
    if (!dirty_any_)
      dirty_ = w;
    dirty_.min_i = std::min(dirty_.min_i, w.min_i);
    dirty_.min_j = std::min(dirty_.min_j, w.min_j);
    dirty_.max_i = std::max(dirty_.max_i, w.max_i);
    dirty_.max_j = std::max(dirty_.max_j, w.max_j);
    dirty_any_ = true;
  }
  last_update_time_ = now;
  last_pose_ = pose;
  return true;
}

void CostmapHost::publishOnce()
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (last_update_time_ <= 0.0)
    return;
  const core::Costmap& c = layered_->costmap();
  const bool geometry_changed = c.originX() != published_origin_x_ || c.originY() != published_origin_y_ ||
                                c.sizeX() != published_size_x_ || c.sizeY() != published_size_y_;
  const ros::Time stamp = ros::Time::now();
  if (need_full_ || params_.always_send_full_costmap || geometry_changed)
  {
    nav_msgs::OccupancyGrid grid;
    grid.header.frame_id = params_.global_frame;
    grid.header.stamp = stamp;
    grid.info.map_load_time = stamp;
    grid.info.resolution = c.resolution();
    grid.info.width = c.sizeX();
    grid.info.height = c.sizeY();
    grid.info.origin.position.x = c.originX();
    grid.info.origin.position.y = c.originY();
    grid.info.origin.orientation.w = 1.0;
    grid.data.resize(static_cast<std::size_t>(c.sizeX()) * c.sizeY());
    const std::uint8_t* d = c.data();
    for (std::size_t k = 0; k < grid.data.size(); ++k)
      grid.data[k] = core::costToOccupancy(d[k]);
    costmap_pub_.publish(grid);
    need_full_ = false;
    published_origin_x_ = c.originX();
    published_origin_y_ = c.originY();
    published_size_x_ = c.sizeX();
    published_size_y_ = c.sizeY();
  }
  else if (dirty_any_ && !dirty_.empty())
  {
    map_msgs::OccupancyGridUpdate u;
    u.header.frame_id = params_.global_frame;
    u.header.stamp = stamp;
    u.x = dirty_.min_i;
    u.y = dirty_.min_j;
    u.width = dirty_.max_i - dirty_.min_i;
    u.height = dirty_.max_j - dirty_.min_j;
    u.data.reserve(static_cast<std::size_t>(u.width) * u.height);
    for (int j = dirty_.min_j; j < dirty_.max_j; ++j)
      for (int i = dirty_.min_i; i < dirty_.max_i; ++i)
        u.data.push_back(core::costToOccupancy(c.getCost(i, j)));
    updates_pub_.publish(u);
  }
  dirty_any_ = false;

  geometry_msgs::PolygonStamped fp;
  fp.header.frame_id = params_.global_frame;
  fp.header.stamp = stamp;
  const double yaw = tf2::getYaw(last_pose_.pose.orientation);
  for (const auto& p : core::transformFootprint(last_pose_.pose.position.x, last_pose_.pose.position.y, yaw,
                                                layered_->footprint().polygon))
  {
    geometry_msgs::Point32 q;
    q.x = static_cast<float>(p.x);
    q.y = static_cast<float>(p.y);
    fp.polygon.points.push_back(q);
  }
  footprint_pub_.publish(fp);
}

bool CostmapHost::isCurrent() const
{
  return staleReason().empty();
}

std::string CostmapHost::staleReason() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (last_update_time_ <= 0.0)
    return "no update yet";
  const double max_age = std::max(1.0, params_.update_frequency > 0.0 ? 3.0 / params_.update_frequency : 1.0);
  const double age = ros::Time::now().toSec() - last_update_time_;
  if (age > max_age)
    return "last update " + std::to_string(age) + " s ago";
  const auto stale = layered_->staleLayers();
  if (!stale.empty())
  {
    std::string s = "stale layer(s):";
    for (const auto& n : stale)
      s += " " + n;
    return s;
  }
  return "";
}

}  // namespace social_layer
