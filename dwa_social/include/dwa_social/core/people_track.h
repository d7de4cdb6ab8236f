// The latest tracked people a host received, as the planner's input of one control cycle: each person
// aged by the time since the message stamp, nobody when the message is older than people_timeout (or
// from the future by more). Shared by the navigator and the nav_core adapter; not thread-safe (the host
// holds its lock).
#pragma once

#include <vector>

#include "dwa_social/core/people_prediction.h"
#include "social_layer/core/personal_space.h"

namespace dwa_social
{
namespace core
{
class PeopleTrack
{
public:
  //! People of one message (planner frame), its stamp and when it was received (s, one clock).
  void set(std::vector<social_layer::core::PersonState> people, double stamp, double received);
  //! A message was ever received (the people watchdog starts then).
  bool received() const { return received_any_; }
  double lastReceived() const { return received_; }
  //! Seconds from the last message's stamp to `now`.
  double age(double now) const { return now - stamp_; }
  //! The people aged to `now`; empty when there are none or |age| > timeout (`too_old` says which).
  std::vector<PredictedPerson> at(double now, double timeout, bool* too_old = nullptr) const;

private:
  std::vector<social_layer::core::PersonState> people_;
  double stamp_ = 0.0;
  double received_ = 0.0;
  bool received_any_ = false;
};

}  // namespace core
}  // namespace dwa_social
