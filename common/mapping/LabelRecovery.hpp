#pragma once

#include "geometry/Polygon2.hpp"
#include "mapping/EdgeIndex.hpp"
#include "mapping/MappingConfig.hpp"

namespace ariadne::mapping {

/// Totals of one relabelling, m.
struct RelabelStats {
    double seen_m = 0.0;
    double unseen_m = 0.0;
    double uncovered_m = 0.0;  ///< lying on no input edge (Clipper artefacts): labelled unseen
};

/// A relabelled ring and the lengths of its labels.
struct RelabeledRing {
    geometry::LabeledRing ring;
    RelabelStats stats;
};

/// Labels a ring that a union produced (map frame, m) from the input edges it lies on: the parts
/// of an edge that lie on a seen input edge (collinear within config.label_tolerance_m, parallel
/// within config.label_max_angle_rad, overlapping) are seen; the rest is unseen, including parts
/// lying on no input edge. Edges are split where the label changes; runs shorter than
/// config.min_label_run_m inside an edge take their neighbours' label.
RelabeledRing RelabelRing(const geometry::Ring2& ring, const EdgeIndex& inputs,
                          const UnionConfig& config);

}  // namespace ariadne::mapping
