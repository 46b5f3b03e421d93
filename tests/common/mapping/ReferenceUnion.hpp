#pragma once

// Independent references for the labelled union (tests only): the union as one Clipper sweep over
// every input ring, and a brute-force check of the labels.

#include <vector>

#include "geometry/Polygon2.hpp"
#include "mapping/LabeledUnion.hpp"
#include "mapping/MappingConfig.hpp"

namespace ariadne::mapping::test {

/// The labelled union the plain way: every ring of every input (outer rings CCW, holes CW) in one
/// Clipper union with the non-zero rule, Clipper's CleanPolygon, the same sliver rule, and the
/// labels recovered from all input edges. No hole pieces, no planning, no turned sweep.
UnionResult ReferenceUnion(const std::vector<geometry::LabeledPolygon>& inputs,
                           const UnionConfig& config);

/// Labels checked by brute force: for the midpoint of every result edge longer than
/// 4 config.label_tolerance_m, the label it must have (seen when an input seen edge parallel within
/// config.label_max_angle_rad passes within config.label_tolerance_m of it; unseen otherwise).
/// Shorter edges (rounding at crossings) take their neighbours' label and are not checked. Returns
/// the total length of the checked edges whose label differs, m.
double MislabelledLength(const UnionResult& result,
                         const std::vector<geometry::LabeledPolygon>& inputs,
                         const UnionConfig& config);

}  // namespace ariadne::mapping::test
