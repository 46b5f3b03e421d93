#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/Polygon2.hpp"
#include "world/World.hpp"

namespace ariadne::world {

/// Triangles (indices into `ring`, counter-clockwise) covering a simple counter-clockwise
/// polygon, by ear clipping; n - 2 triangles for n vertices.
std::vector<std::array<std::uint32_t, 3>> TriangulatePolygon(const geometry::Ring2& ring);

/// Appends the prism's side, top and bottom faces (normals pointing out) for object `object`.
void AppendPrism(const PrismSolid& prism, std::int32_t object, TriangleMesh& mesh);

/// Appends a cylinder as a prism over CirclePolygon(segments) for object `object`.
void AppendCylinder(const CylinderSolid& cylinder, int segments, std::int32_t object,
                    TriangleMesh& mesh);

}  // namespace ariadne::world
