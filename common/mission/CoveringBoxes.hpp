#pragma once

#include <vector>

#include "geometry/OrientedBox.hpp"
#include "mission/ConvexRegion.hpp"

namespace ariadne::mission {

/// Boxes whose union covers a convex region more tightly than its least-area box, for the
/// planner, which knows obstacles only as boxes (docs/algorithms.md, "Covering boxes"). The
/// region is cut in strips strip_m wide across the long axis of `box` (its least-area box), and
/// each strip's part of the region gets the box of that part in the strip's frame; neighbouring
/// strips whose sides lie within tolerance_m of each other are joined. The union holds the
/// region (every point of it lies in the box of its strip); a box reaches at most
/// strip_m * tan(a) beyond it, a the angle of the region's side to the axis. `box` itself when
/// the region has fewer than 3 vertices or one strip would do. z range of `box`.
std::vector<geometry::OrientedBox> CoveringBoxes(const ConvexRegion& region,
                                                 const geometry::OrientedBox& box, double strip_m,
                                                 double tolerance_m);

}  // namespace ariadne::mission
