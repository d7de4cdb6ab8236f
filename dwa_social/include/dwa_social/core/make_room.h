// Making room: stepping out of the way of a person who waits for the robot.
//
// When people close the only route (a person in a door, on the far side of it) the navigator has no
// global plan and stands (waiting for people). If that person waits for the robot in turn - a walker
// who keeps his distance from a robot standing just past the door he wants to walk through - both wait
// until people_blocked_patience aborts the goal (session 7: 3 of 9 pedestrian seeds of the smoke
// suite's doorway with walkers left to the DWA). People resolve it by stepping back; so does the robot:
// after make_room_after s of such a wait, with the nearest tracked person closer than
// make_room_distance, it drives to a point farther from everybody (this module picks it) and waits
// there; it makes room again after another make_room_after s while someone is still that close. The
// navigator (NavigationSupervisor) decides when, this module where.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dwa_social/core/people_prediction.h"
#include "dwa_social/core/trajectory.h"
#include "social_layer/core/grid_view.h"

namespace dwa_social
{
namespace core
{
struct MakeRoomParams
{
  double after = 3.0;  // s waiting for people without a global plan before making room, >= 0 (0 = never)
  double distance = 2.5;  // m, centre distance to the nearest person the robot makes room up to, > 0
  //! @throws std::invalid_argument naming the parameter (make_room_after, make_room_distance).
  void validate() const;
  bool enabled() const { return after > 0.0; }
};

//! Where to make room, or nothing: no finite person within `distance` of the robot (nobody to make room
//! for), or no direction leads to free space. Candidate directions: away from the nearest person
//! (predicted to now), then rotated by +-30, +-60, +-90 deg; the step is the distance still missing to
//! `distance` (at least 0.3 m). A candidate counts when every cell along the straight segment (every
//! half resolution) lies on the grid below 253 (INSCRIBED_INFLATED_OBSTACLE at the centre of a round
//! robot; unknown 255 refuses) and its end is at least 0.25 m farther from the nearest person than
//! the robot is now; of those the one farthest from everybody wins (ties: the smaller rotation).
//! The returned pose faces along the step. People and robot in the grid's frame. `why` (optional)
//! says why nothing was found.
std::optional<Pose2> makeRoomTarget(const Pose2& robot, const std::vector<PredictedPerson>& people,
                                    const social_layer::core::GridView& grid, const MakeRoomParams& params,
                                    std::string* why = nullptr);

}  // namespace core
}  // namespace dwa_social
