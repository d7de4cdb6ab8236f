// Social speed limit: V_s near people. The forward speed limit falls linearly with the centre distance
// to the nearest tracked person ahead of the robot, from max_vel_x at `people_slow_distance` to
// `people_slow_speed` at contact (robot circumscribed radius + the person's body radius), and the
// dynamic window is formed with that limit (dynamicWindow brakes as hard as V_d allows when the robot is
// faster). People walk among each other at a speed that leaves them time to react; a robot that keeps
// its full speed within a metre of a walker leaves neither of them any (the crowd contacts of the suite
// were at 0.5 m/s, the robot turning hard beside a walker). A person behind the robot (more than the
// contact distance behind its centre, along its heading) does not slow it: slowing for a walker
// overtaking from behind only makes the overtaking take longer.
#pragma once

#include <vector>

#include "dwa_social/core/people_prediction.h"
#include "dwa_social/core/trajectory.h"

namespace dwa_social
{
namespace core
{
struct SocialSpeedLimitParams
{
  double slow_distance = 0.0;  // m, centre distance below which the forward limit falls; 0 = off, >= 0
  double slow_speed = 0.2;  // m/s, the forward limit at contact distance, >= 0

  //! @throws std::invalid_argument naming `people_slow_distance` / `people_slow_speed`.
  void validate() const;
};

//! m/s, the forward speed limit for a robot at `robot` with `people` (each extrapolated by its age to now;
//! non-finite ones skipped), `contact_distance` (m) = robot circumscribed radius + body radius, and the
//! static limit `max_vel_x` (m/s). `max_vel_x` when the limit is off or nobody ahead is nearer than
//! slow_distance; never above max_vel_x.
double socialSpeedLimit(const Pose2& robot, const std::vector<PredictedPerson>& people, double contact_distance,
                        double max_vel_x, const SocialSpeedLimitParams& params);

}  // namespace core
}  // namespace dwa_social
