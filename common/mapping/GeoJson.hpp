#pragma once

#include <filesystem>
#include <string>

#include "mapping/MultiSliceMap.hpp"

namespace ariadne::mapping {

/// Version of the Ariadne map layout inside GeoJSON (member "ariadne_map").
inline constexpr int kGeoJsonMapVersion = 1;

/// The map as a GeoJSON FeatureCollection in the map frame (x east, y north, metres; not WGS84):
/// a member "ariadne_map" {version, frame, units, slices[{height_m, half_thickness_m}]}; per
/// polygon a Polygon feature (outer ring CCW then holes CW, rings closed) with properties
/// {kind: "free_space", slice, height_m, polygon, edge_labels: one array of "seen"/"unseen" per
/// ring}; per edge a LineString feature {kind: "edge", slice, height_m, polygon, ring, edge,
/// label: "seen"|"unseen"}; per scan a Point feature {kind: "viewpoint", index, heading_rad,
/// fan_rad}. Numbers are written so that ReadGeoJson gives back exactly the same doubles.
/// indent < 0 writes one line.
std::string WriteGeoJson(const MapSnapshot& map, int indent = -1);

/// A map read back from GeoJSON, or why it could not be.
struct GeoJsonReadResult {
    MapSnapshot map;
    bool ok = false;
    std::string error;  ///< "<JSON pointer>: <what is wrong>" (file reads prefix "<file>: ")
};

/// Parses the layout WriteGeoJson writes. Checks the structure, every number, closed rings,
/// orientation (outer CCW, holes CW), one label per edge, and that every edge LineString matches
/// its polygon's edge and label; the first problem found is reported with its JSON pointer.
GeoJsonReadResult ReadGeoJson(const std::string& text);

/// Reads and parses a file; I/O problems are reported like parse problems.
GeoJsonReadResult ReadGeoJsonFile(const std::filesystem::path& path);

/// Writes WriteGeoJson(map, indent) to a file; returns an error message, empty on success.
std::string WriteGeoJsonFile(const std::filesystem::path& path, const MapSnapshot& map,
                             int indent = 1);

}  // namespace ariadne::mapping
