#pragma once

#include <string>

#include "dds/Decoded.hpp"
#include "geometry/OrientedBox.hpp"
#include "geometry/Polygon2.hpp"
#include "idl/AriadneMap.h"

namespace ariadne::conversions {

/// geometry::LabeledRing / LabeledPolygon <-> IDL (vertices and labels exact both ways).
idl::LabeledRing ToIdl(const geometry::LabeledRing& ring);
idl::LabeledPolygon ToIdl(const geometry::LabeledPolygon& polygon);
/// Wire -> polygon, validated: >= 3 finite vertices per ring, one label per edge, labels
/// EDGE_SEEN or EDGE_UNSEEN.
dds::Decoded<geometry::LabeledPolygon> FromIdl(const idl::LabeledPolygon& polygon);

/// geometry::OrientedBox <-> idl::ObjectBox (exact both ways).
idl::ObjectBox ToIdl(const geometry::OrientedBox& box);
/// Wire -> box, validated: finite, half extents >= 0, z_min <= z_max.
dds::Decoded<geometry::OrientedBox> FromIdl(const idl::ObjectBox& box);

/// Whole-message checks for the mapper's topics (every polygon/box/candidate as above, enums in
/// range, finite numbers); the value is the sample itself.
dds::Decoded<idl::MapUpdate> Validated(const idl::MapUpdate& map);
dds::Decoded<idl::ObjectsUpdate> Validated(const idl::ObjectsUpdate& objects);
dds::Decoded<idl::PlanUpdate> Validated(const idl::PlanUpdate& plan);
dds::Decoded<idl::PoseCorrection> Validated(const idl::PoseCorrection& correction);

}  // namespace ariadne::conversions
