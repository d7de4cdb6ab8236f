// The critics as configuration (DWB's style): `critics` in PlannerParams lists them by name in scoring
// order, each critic's weight is its `<name>/scale` (CriticWeights) and its own parameters are
// `<name>/<param>`. The default list and scales are the objective of the paper plus the project's terms
// (the order of ~critic_scores' rows). The factory makes a critic from its name and re-applies changed
// parameters to a live one (keeping its memory); an unknown name is refused naming it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dwa_social/core/critic.h"
#include "dwa_social/core/planner_params.h"

namespace dwa_social
{
namespace core
{
//! Every critic the factory makes, in the default scoring order.
const std::vector<std::string>& knownCritics();

//! @throws std::invalid_argument naming an unknown or repeated critic (and the known ones).
void validateCriticList(const std::vector<std::string>& names);

//! The configured scale (weight before the stall relaxation) of critic `name`; 0 for a critic without
//! one (oscillation only rejects). @throws std::invalid_argument for an unknown name.
double criticScale(const std::string& name, const PlannerParams& params);

//! A new critic `name` configured from `params`. @throws std::invalid_argument for an unknown name.
std::unique_ptr<Critic> makeCritic(const std::string& name, const PlannerParams& params);

//! Re-apply `params` (scale and the critic's own parameters) to a critic made by makeCritic.
void configureCritic(Critic& critic, const PlannerParams& params);

}  // namespace core
}  // namespace dwa_social
