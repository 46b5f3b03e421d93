#pragma once

#include <polyclipping/clipper.hpp>

namespace ariadne::mapping {

/// True only when Clipper's CleanPolygon(path, distance) would return `path` as it is: at least
/// three vertices within ±2^30 units, and every vertex's triangle with its two neighbours with
/// all three heights above `distance`. That puts every vertex farther than `distance` from its
/// neighbours and from the line through them, and each neighbour farther than that from the line
/// through the other two, so none of CleanPolygon's tests (a vertex near its neighbour, near its
/// neighbour's neighbour, or nearly on the line between its neighbours, measured at whichever of
/// the three lies between the others) removes a vertex. A sufficient condition: exact in
/// integers and kept a margin clear of Clipper's double rounding. Integer units.
bool CleaningKeepsEveryVertex(const ClipperLib::Path& path, double distance);

/// CleanPolygon(path, distance), skipped where CleaningKeepsEveryVertex says it changes nothing.
void CleanPolygonWhereNeeded(ClipperLib::Path& path, double distance);

}  // namespace ariadne::mapping
