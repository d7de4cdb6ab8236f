// The navigator's watchdog decision, ROS-free: why the robot must not drive now, from the ages of its
// inputs (odom, scan, the people tracker once heard from, the local costmap's last update). Times are
// seconds of one clock (ROS time in the navigator); an age beyond the timeout in either direction (a
// stamp from the future) is stale. Whether every costmap layer is current is the host's to add.
#pragma once

#include <string>

namespace dwa_social
{
namespace core
{
struct WatchdogParams
{
  double odom_timeout = 0.5;  // s, > 0
  double scan_timeout = 0.5;  // s, 0 = no scan watchdog
  double people_watchdog_timeout = 0.5;  // s, once people were received; 0 = off
  double costmap_timeout = 1.0;  // s, > 0
};

struct WatchdogInputs
{
  bool have_odom = false;
  double odom_stamp = 0.0;  // s
  bool have_scan = false;
  double scan_stamp = 0.0;  // s
  bool have_people = false;  // a People message was ever received
  double people_received = 0.0;  // s, when the last one was taken
  double costmap_update_time = 0.0;  // s, last successful local costmap update; <= 0: none yet
  // topic names for the reasons
  std::string odom_topic = "odom", scan_topic = "scan", people_topic = "people";
};

//! "" when every input is fresh, else the first stale one (odom, scan, people, costmap) with its age.
std::string staleInputReason(const WatchdogParams& params, const WatchdogInputs& in, double now);

}  // namespace core
}  // namespace dwa_social
