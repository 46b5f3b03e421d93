#pragma once

#include <cstdint>

#include "mapping/LabeledMap.hpp"
#include "mission/Explorer.hpp"
#include "planning/PlanResult.hpp"
#include "planning/Reachability.hpp"

namespace ariadne::mission {

/// The next-best-view planner's own choice (its view and route).
ViewChoice ChooseNextBestView(const planning::NextBestViewPlan& plan);

/// Baseline `random`: among the candidates the planner rated admissible (footprint free, enough
/// unseen gain and overlap), one drawn at random (seeded) that the check proves directly
/// reachable. When none is directly reachable, the planner's own routed view is taken (how says
/// so). Uses only the plan's public candidates and the injected check.
ViewChoice ChooseRandomView(const planning::NextBestViewPlan& plan,
                            const planning::ReachabilityCheck& check, std::uint64_t seed);

/// Baseline `frontier`: the unseen edge (of the first slice, longer than 0.2 m) nearest to the
/// robot, approached by the admissible candidate nearest to its midpoint that is directly
/// reachable, heading towards the midpoint; farther edges are tried in order. Falls back like
/// ChooseRandomView.
ViewChoice ChooseFrontierView(const planning::NextBestViewPlan& plan, const mapping::SliceMap& map,
                              const planning::ReachabilityCheck& check);

}  // namespace ariadne::mission
