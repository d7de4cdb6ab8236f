#include "dwa_social/core/input_watchdog.h"

#include <cstdio>

namespace dwa_social
{
namespace core
{
namespace
{
bool tooOld(double age, double timeout)
{
  return age > timeout || age < -timeout;
}
}  // namespace

std::string staleInputReason(const WatchdogParams& params, const WatchdogInputs& in, double now)
{
  char buf[256];
  if (!in.have_odom)
    return "no odom received on '" + in.odom_topic + "'";
  const double odom_age = now - in.odom_stamp;
  if (tooOld(odom_age, params.odom_timeout))
  {
    std::snprintf(buf, sizeof(buf), "odom is %.2f s old (odom_timeout %.2f s)", odom_age, params.odom_timeout);
    return buf;
  }
  if (params.scan_timeout > 0.0)
  {
    if (!in.have_scan)
      return "no scan received on '" + in.scan_topic + "'";
    const double scan_age = now - in.scan_stamp;
    if (tooOld(scan_age, params.scan_timeout))
    {
      std::snprintf(buf, sizeof(buf), "scan is %.2f s old (scan_timeout %.2f s)", scan_age, params.scan_timeout);
      return buf;
    }
  }
  // People: once the tracker has been heard from, its silence means the robot would drive blind to people.
  if (params.people_watchdog_timeout > 0.0 && in.have_people)
  {
    const double silent = now - in.people_received;
    if (tooOld(silent, params.people_watchdog_timeout))
    {
      std::snprintf(buf, sizeof(buf), "no people on '%s' for %.2f s (people_watchdog_timeout %.2f s)",
                    in.people_topic.c_str(), silent, params.people_watchdog_timeout);
      return buf;
    }
  }
  if (in.costmap_update_time <= 0.0)
    return "local costmap not updated yet (waiting for TF / the first update)";
  const double costmap_age = now - in.costmap_update_time;
  if (costmap_age > params.costmap_timeout)
  {
    std::snprintf(buf, sizeof(buf), "local costmap is %.2f s old (costmap_timeout %.2f s)", costmap_age,
                  params.costmap_timeout);
    return buf;
  }
  return "";
}

}  // namespace core
}  // namespace dwa_social
