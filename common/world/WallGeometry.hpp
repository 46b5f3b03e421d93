#pragma once

#include <vector>

#include "world/World.hpp"
#include "world/WorldBuilder.hpp"

namespace ariadne::world {

/// The solid pieces of a walls object: every segment is a slab of the wall's thickness centred
/// on the polyline, mitred against its neighbours at joints (butt ends at the ends of an open
/// polyline, square ends where a joint turns by more than ~150 deg), split along the segment at
/// its openings' edges; above and below each opening the slab continues. World frame, m.
std::vector<PrismSolid> WallPieces(const WallsSpec& spec);

/// Convex polygon clipped to the half plane {p : dir . p >= offset} (Sutherland-Hodgman).
geometry::Ring2 ClipHalfPlane(const geometry::Ring2& polygon, const Eigen::Vector2d& dir,
                              double offset);

}  // namespace ariadne::world
