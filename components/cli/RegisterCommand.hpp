#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>

namespace CLI {
class App;
}

/// `ariadne register`: pairwise registration of two point cloud files, printed as JSON.
/// The CLI framework (main, other subcommands) lives elsewhere; the lead wires this in with
/// RegisterRegister(app).
namespace ariadne::components::cli {

/// Options of `ariadne register`. Lengths in metres, angles in degrees.
struct RegisterOptions {
    std::string source_path;          ///< cloud to move (any format io::ReadPointCloud reads)
    std::string target_path;          ///< cloud to register onto
    std::array<double, 6> initial{};  ///< guess of T_target_source: x y z (m) roll pitch yaw (deg)
    double voxel_m = 0.1;             ///< voxel filter for both clouds (0 = none)
    std::string method = "point_to_plane";  ///< or "point_to_point"
    std::string loss = "huber";             ///< "none", "huber", "cauchy"
    double max_distance_m = 1.0;            ///< initial correspondence distance
    double final_distance_m = 0.25;         ///< final correspondence distance
    bool ceres = true;                      ///< Ceres refinement
    bool drop_origin_points = false;        ///< drop exact (0,0,0) points while reading
    double min_range_m = 0.0;               ///< reader range filter (0 = off)
    double max_range_m = 0.0;               ///< reader range filter (0 = off)
};

/// Reads both clouds, registers source onto target and returns the JSON report:
/// {"T_target_source": 4x4 row-major, "converged", "status", "iterations", "rmse_m", "inliers",
///  "inlier_fraction", "xyz_m", "rpy_deg", "degenerate", "constraint": {...}, "message", ...}.
/// Any failure (bad option, unreadable file) gives {"error": "..."} instead; never throws.
nlohmann::json RunRegister(const RegisterOptions& options);

/// Adds the `register` subcommand to `app`. Its callback prints RunRegister's JSON on stdout
/// and throws CLI::RuntimeError(1) when the report is an error or the registration failed.
void RegisterRegister(CLI::App& app);

}  // namespace ariadne::components::cli
