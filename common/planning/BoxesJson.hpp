#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/OrientedBox.hpp"

namespace ariadne::planning {

/// Object boxes read from a JSON file, map frame, metres (the world format's box conventions):
/// ```json
/// {"format": "ariadne-boxes/1",
///  "boxes": [{"name": "desk", "center": [12.0, 8.0, 0.38], "size": [1.6, 0.8, 0.76], "yaw": 30}]}
/// ```
/// center = the box's 3D centre, size = full extents along its own x, y and z, yaw in degrees
/// counter-clockwise about +z (optional, default 0), name optional. Unknown keys are errors.
struct BoxesReadResult {
    std::vector<geometry::OrientedBox> boxes;
    std::vector<std::string> names;   ///< one per box, "" when unnamed
    std::vector<std::string> errors;  ///< "FILE:LINE: boxes[2].size: ..."; empty on success
    bool Ok() const { return errors.empty(); }
};

/// Parses the text of a boxes file; source_name names it in the errors.
BoxesReadResult ParseBoxesJson(std::string_view text, const std::string& source_name);

/// Reads and parses a boxes file.
BoxesReadResult ReadBoxesJson(const std::filesystem::path& path);

}  // namespace ariadne::planning
