#include "evaluation/EvaluationConfig.hpp"

#include <cmath>

namespace ariadne::evaluation {

namespace {

void Positive(double v, const char* name, std::vector<std::string>& errors) {
    if (!(v > 0.0) || !std::isfinite(v)) errors.push_back(std::string(name) + " must be > 0");
}

}  // namespace

std::vector<std::string> Validate(const EvaluationConfig& c) {
    std::vector<std::string> errors;
    if (std::isnan(c.area.seed_x_m) != std::isnan(c.area.seed_y_m)) {
        errors.push_back("area.seed_x_m and area.seed_y_m must both be set or both be NaN");
    }
    Positive(c.area.mesh_thickness_m, "area.mesh_thickness_m", errors);
    const SurfaceConfig& s = c.surface;
    Positive(s.sample_spacing_m, "surface.sample_spacing_m", errors);
    Positive(s.viewpoint_spacing_m, "surface.viewpoint_spacing_m", errors);
    if (!(s.viewpoint_clearance_m >= 0.0)) {
        errors.push_back("surface.viewpoint_clearance_m must be >= 0");
    }
    Positive(s.scanner_height_m, "surface.scanner_height_m", errors);
    Positive(s.max_range_m, "surface.max_range_m", errors);
    if (!(s.min_elevation_deg >= -90.0 && s.min_elevation_deg < s.max_elevation_deg &&
          s.max_elevation_deg <= 90.0)) {
        errors.push_back("surface elevations must satisfy -90 <= min < max <= 90 deg");
    }
    if (!(s.occlusion_tolerance_m >= 0.0)) {
        errors.push_back("surface.occlusion_tolerance_m must be >= 0");
    }
    Positive(s.covered_distance_m, "surface.covered_distance_m", errors);
    if (s.max_rays_per_sample < 1) errors.push_back("surface.max_rays_per_sample must be >= 1");
    if (s.threads < 0) errors.push_back("surface.threads must be >= 0");
    Positive(c.collision.body.length_m, "collision.body.length_m", errors);
    Positive(c.collision.body.width_m, "collision.body.width_m", errors);
    Positive(c.collision.body.height_m, "collision.body.height_m", errors);
    Positive(c.collision.max_step_m, "collision.max_step_m", errors);
    Positive(c.collision.max_step_rad, "collision.max_step_rad", errors);
    return errors;
}

}  // namespace ariadne::evaluation
