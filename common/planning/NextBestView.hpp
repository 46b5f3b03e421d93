#pragma once

#include "planning/PlanResult.hpp"
#include "planning/PlanningConfig.hpp"
#include "planning/PlanningInput.hpp"
#include "planning/Reachability.hpp"

namespace ariadne::planning {

/// One next-best-view planning step (paper, section 3, with the extensions in
/// docs/algorithms.md): a plan per slice (PlanSlice), then the slices compared by the chosen
/// view's gain summed over every slice (a 3D scan sees all heights at once) times its distance
/// and rotation terms; the highest combined score wins, ties going to the lower slice index.
///
/// Never throws on bad input: an invalid config, a NaN, an empty map, a pose outside the map or
/// the end of exploration come back as status and reason. `check` is the injected trajectory
/// check (the motion module's rollout); empty means reachability is not checked.
NextBestViewPlan PlanNextBestView(const PlanningInput& input, const PlanningConfig& config,
                                  const ReachabilityCheck& check = {});

}  // namespace ariadne::planning
