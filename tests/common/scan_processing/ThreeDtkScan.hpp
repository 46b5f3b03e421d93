#pragma once

#include <filesystem>
#include <string>

#include "geometry/Scan3D.hpp"

namespace ariadne::scan_processing::test {

/// A 3DTK `scanNNN.3d` file of ../shared/data/real-scans/3dtk-dat (see its README, section 1):
/// 226 lines of 360 points, "x y z" in cm in 3DTK's left-handed frame (y up, z forward), one
/// line per pitch of a nodding SICK scanner. Loaded as an organised Scan3D with explicit cell
/// points in the robot frame (x = z3, y = -x3, z = y3 + sensor_height_m, metres); returns at
/// r <= 48 cm or r >= 3270 cm are invalid, as the README says.
struct ThreeDtkScan {
    bool ok = false;
    std::string error;  ///< file, line and what is wrong
    geometry::Scan3D scan;
};

/// Reads one file. The data set does not say how high the scanner was; sensor_height_m places
/// the robot-frame origin that far below it (levelling measures the real floor).
ThreeDtkScan LoadThreeDtkScan(const std::filesystem::path& file, double sensor_height_m);

}  // namespace ariadne::scan_processing::test
