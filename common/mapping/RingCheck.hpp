#pragma once

#include "geometry/Polygon2.hpp"

namespace ariadne::mapping {

/// Exact simplicity test: the ring's vertices are snapped to a grid of `resolution_m` and every
/// pair of non-adjacent edges is tested with exact integer orientation predicates, so collinear
/// edges (a wall interrupted by the shadow of a leg) are never mistaken for crossing ones, as
/// floating-point predicates can. True when no two non-adjacent edges share a point and no edge
/// has zero length on the grid. Rings wider than 2e9 resolutions use a coarser grid.
bool IsSimpleExact(const geometry::Ring2& ring, double resolution_m = 1e-6);

}  // namespace ariadne::mapping
