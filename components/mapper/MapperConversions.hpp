#pragma once

#include <cstdint>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "idl/AriadneMap.h"
#include "mapping/MultiSliceMap.hpp"
#include "mission/Explorer.hpp"

// The mapper's outgoing messages from the mission core's results (components/conversions does
// the polygons and boxes; this file assembles whole messages). Map frame, metres, sim seconds.
namespace ariadne::components::mapper {

/// The whole current map (every slice, every polygon), version `sequence`.
idl::MapUpdate ToMapUpdate(const mapping::MapSnapshot& map, std::uint64_t sequence,
                           std::uint64_t scans_merged, double stamp_s);

/// One planning round: every rated candidate of every slice (score = the checked score, or the
/// upper bound V exp(-c1 |p - r|) exp(-c2 |rotation|) for candidates that were not checked),
/// the outcome, and the configured planner's choice with its reason.
idl::PlanUpdate ToPlanUpdate(const mission::ScanCycleResult& cycle, std::uint64_t sequence,
                             double stamp_s);

/// The object boxes found so far (no surfaces: the mission core keeps only the boxes).
idl::ObjectsUpdate ToObjectsUpdate(const std::vector<geometry::OrientedBox>& boxes,
                                   std::uint64_t sequence, std::uint64_t scan_sequence,
                                   double stamp_s);

}  // namespace ariadne::components::mapper
