// Replanning hysteresis: whether the navigator switches from the global plan it follows to a new one.
//
// The navigator replans at planner_frequency on a global costmap that holds people's personal spaces.
// Around a person or through a crowd two routes often cost nearly the same, and the cheaper one changes
// with every step people take; adopting whichever is cheaper at each replan swings the robot between
// them (it loops, and it never commits to a passing side). The policy keeps the current plan unless it
// is blocked, or a new plan saves more than `hysteresis` times what the current plan's remaining cost
// exceeds a lower bound of every plan's cost (the straight-line distance to the goal: a free step costs
// its length), both evaluated on the same costmap (GlobalPlanner::pathCost).
//
// Measuring the saving against the excess rather than against the whole cost keeps the rule the same
// on a 5 m and a 30 m route: a person who steps onto a long straight plan adds a few metres' worth of
// cost that a detour saves almost entirely, and the detour is taken; two routes around the same group
// differ by a small part of what either costs above the straight line, and the robot keeps its side.
// With lower_bound 0 the rule is "cheaper than (1 - hysteresis) x the current cost".
#pragma once

namespace dwa_social
{
namespace core
{
struct ReplanPolicy
{
  double hysteresis = 0.5;  // fraction of the current plan's excess cost a new plan must save, [0, 1)

  //! @throws std::invalid_argument naming `replan_hysteresis`.
  void validate() const;

  //! Adopt the new plan? `current_cost` is the remaining cost of the followed plan on this costmap
  //! (+inf when it is blocked, NaN/negative when there is none), `new_cost` the new plan's cost,
  //! `lower_bound` a cost no plan from here can beat (the straight-line distance robot -> goal in free
  //! step costs; 0 or non-finite = none, the saving is then measured against the whole cost).
  bool adoptNew(double current_cost, double new_cost, double lower_bound = 0.0) const;
};

}  // namespace core
}  // namespace dwa_social
