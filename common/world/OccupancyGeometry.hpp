#pragma once

#include <vector>

#include "world/World.hpp"
#include "world/WorldBuilder.hpp"

namespace ariadne::world {

/// The solids of an occupancy map, world frame: maximal rectangles of occupied pixels (runs of
/// a row merged with identical runs of the rows below), and, where two occupied pixels touch
/// only at a corner, two small triangles (legs of a quarter pixel) in the free pixels at that
/// corner that join them, so that no ray or footprint slips between diagonal pixels.
/// All from the floor to spec.height_m.
std::vector<PrismSolid> OccupancyPieces(const OccupancyMapSpec& spec);

/// The map's extent (the image rectangle) in the world frame, counter-clockwise.
geometry::Ring2 OccupancyExtent(const OccupancyMapSpec& spec);

}  // namespace ariadne::world
