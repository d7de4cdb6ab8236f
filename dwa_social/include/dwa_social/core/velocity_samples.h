// Turn-rate samples of the dynamic window. Fox et al. sample the window on an even grid; centred on the
// measured w, an even count of samples never contains w itself nor 0, so a robot driving straight picks
// +0.01 and -0.01 rad/s in turn (the command chatters at half the control rate, which is most of the
// angular jerk of a straight run). Here the grid is kept, but the sample nearest to "keep the current turn
// rate" (the last command) and the one nearest to 0 are moved onto those values when they lie in the
// window: holding the command and driving straight are always candidates.
#pragma once

#include <vector>

#include "dwa_social/core/dynamic_window.h"

namespace dwa_social
{
namespace core
{
//! n evenly spaced values over [in.min, in.max] (one value: in.max), then the value nearest `hold`
//! (rad/s) set to `hold` and the nearest other value to 0 set to 0, each only when it lies in the
//! interval and n >= 3 (the extremes of a 1- or 2-sample window stay). A `hold` that is not finite is
//! ignored; `anchor_zero` false leaves 0 off. `out` is resized to n.
void turnRateSamples(const Interval& in, int n, double hold, std::vector<double>& out, bool anchor_zero = true);

}  // namespace core
}  // namespace dwa_social
