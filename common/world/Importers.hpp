#pragma once

#include <filesystem>
#include <string>

#include "world/WorldBuilder.hpp"

namespace ariadne::world {

/// Triangles read from a mesh file, in the file's frame and units.
struct MeshImportResult {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::string error;  ///< empty on success: says why the file is missing, unreadable or empty
};

/// Reads OBJ, PLY, STL, Collada, glTF (and whatever else assimp reads) with assimp: node
/// transforms applied, polygons triangulated, points and lines dropped, Collada's up-axis tag
/// ignored (the world file's `up` says how the file is modelled). Fails without triangles.
MeshImportResult ImportMesh(const std::filesystem::path& file);

/// How map_server reads a map image (world-format.md `occupancy_map`).
struct OccupancyThresholds {
    double occupied_thresh = 0.65;  ///< occupancy probability above which a pixel is occupied
    double free_thresh = 0.196;     ///< below which it is free
    bool negate = false;            ///< true: white is occupied
    bool unknown_occupied = true;   ///< pixels between the thresholds: occupied or free
};

/// An image decoded into occupied pixels.
struct OccupancyImportResult {
    int width = 0;
    int height_px = 0;
    std::vector<std::uint8_t> occupied;  ///< row-major from the top row, 1 = occupied
    std::size_t occupied_count = 0;
    std::string error;  ///< empty on success
};

/// Reads a PGM or PNG (grey or colour, read as luminance L in 0..255) and classifies each
/// pixel as map_server does: p = (255 - L) / 255 (p = L / 255 when negated); occupied when
/// p > occupied_thresh, free when p < free_thresh, else unknown. Fails without an occupied pixel.
OccupancyImportResult ImportOccupancyImage(const std::filesystem::path& file,
                                           const OccupancyThresholds& thresholds);

}  // namespace ariadne::world
