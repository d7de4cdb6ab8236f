// One throttle per problem kind. ROS_WARN_THROTTLE keeps one throttle per call site, shared by every
// instance of a plugin (the navigator's global and local social layers, every observation source), so
// one problem hides a different one for the whole period. A ProblemCounter belongs to one instance and
// keeps a throttle and a count per kind: the first occurrence of a kind is reported at once, later ones
// at most once per period, each report with the occurrences since the last one and the total.
// Thread-safe (a multi-threaded spinner runs a plugin's subscriber and timer callbacks concurrently).
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <string>

namespace social_layer
{
namespace core
{
class ProblemCounter
{
public:
  struct Report
  {
    bool due = false;  // report now
    std::size_t since_last = 0;  // occurrences since the previous report of this kind, these included
    std::size_t total = 0;  // occurrences of this kind so far
  };

  //! @param period s between two reports of one kind (> 0; a non-positive period reports every time)
  explicit ProblemCounter(double period = 5.0) : period_(period) {}

  //! Count `n` occurrences of `kind` at time `now` (s, any monotonic clock). A clock that went back
  //! makes the report due (it never silences a kind for longer than the period).
  Report count(const std::string& kind, double now, std::size_t n = 1);

  std::size_t total(const std::string& kind) const;

private:
  struct Kind
  {
    bool reported = false;
    double last_report = 0.0;
    std::size_t since_last = 0;
    std::size_t total = 0;
  };
  double period_;
  mutable std::mutex mutex_;
  std::map<std::string, Kind> kinds_;
};

}  // namespace core
}  // namespace social_layer
