#include "mapping/MappingConfig.hpp"

#include <cmath>
#include <numbers>

namespace ariadne::mapping {
namespace {

/// Collects messages "<prefix><field> <rule>" for failed checks.
class Checker {
  public:
    explicit Checker(std::string prefix) : prefix_(std::move(prefix)) {}

    void Positive(double value, const char* field) {
        if (!(std::isfinite(value) && value > 0.0)) Fail(field, "must be a finite value > 0");
    }
    void NonNegative(double value, const char* field) {
        if (!(std::isfinite(value) && value >= 0.0)) Fail(field, "must be a finite value >= 0");
    }
    void AtLeast(int value, int minimum, const char* field) {
        if (value < minimum) Fail(field, "must be at least " + std::to_string(minimum));
    }
    void Require(bool condition, const char* field, const std::string& rule) {
        if (!condition) Fail(field, rule);
    }
    std::vector<std::string> Take() { return std::move(errors_); }

  private:
    void Fail(const char* field, const std::string& rule) {
        errors_.push_back(prefix_ + field + " " + rule);
    }
    std::string prefix_;
    std::vector<std::string> errors_;
};

void Append(std::vector<std::string>& out, const std::string& prefix,
            const std::vector<std::string>& messages) {
    for (const auto& m : messages) out.push_back(prefix + m);
}

}  // namespace

std::vector<std::string> Validate(const SliceSpec& spec) {
    Checker c("");
    c.Require(std::isfinite(spec.height_m), "height_m", "must be finite");
    c.Positive(spec.half_thickness_m, "half_thickness_m");
    return c.Take();
}

std::vector<std::string> Validate(const SliceConfig& config) {
    Checker c("");
    c.Require(!config.slices.empty() && config.slices.size() <= 5, "slices",
              "must hold one to five slices (has " + std::to_string(config.slices.size()) + ")");
    c.NonNegative(config.min_range_m, "min_range_m");
    c.Require(std::isfinite(config.max_range_m) && config.max_range_m > config.min_range_m,
              "max_range_m", "must be finite and exceed min_range_m");
    c.NonNegative(config.fan_margin_rad, "fan_margin_rad");
    std::vector<std::string> errors = c.Take();
    for (std::size_t i = 0; i < config.slices.size(); ++i) {
        Append(errors, "slices[" + std::to_string(i) + "].", Validate(config.slices[i]));
        for (std::size_t j = 0; j < i; ++j) {
            if (config.slices[i].height_m == config.slices[j].height_m) {
                errors.push_back("slices[" + std::to_string(i) + "].height_m repeats slices[" +
                                 std::to_string(j) + "]");
            }
        }
    }
    return errors;
}

std::vector<std::string> Validate(const LineDetectionConfig& config) {
    Checker c("");
    c.NonNegative(config.decimation_cell_m, "decimation_cell_m");
    c.Positive(config.rho_step_m, "rho_step_m");
    c.Require(std::isfinite(config.theta_step_rad) && config.theta_step_rad > 0.0 &&
                  config.theta_step_rad <= 0.1,
              "theta_step_rad", "must lie in (0, 0.1] rad");
    c.AtLeast(config.max_candidates, 1, "max_candidates");
    c.AtLeast(config.max_rounds, 1, "max_rounds");
    c.Positive(config.inlier_distance_m, "inlier_distance_m");
    c.Positive(config.max_gap_m, "max_gap_m");
    c.Positive(config.see_through_depth_m, "see_through_depth_m");
    c.Require(std::isfinite(config.max_seen_gap_m) && config.max_seen_gap_m >= config.max_gap_m,
              "max_seen_gap_m", "must be finite and at least max_gap_m");
    c.Require(std::isfinite(config.max_gap_angle_rad) && config.max_gap_angle_rad >= 0.0 &&
                  config.max_gap_angle_rad <= 0.2,
              "max_gap_angle_rad", "must lie in [0, 0.2] rad");
    c.AtLeast(config.min_line_points, 2, "min_line_points");
    c.Positive(config.min_line_length_m, "min_line_length_m");
    c.NonNegative(config.corner_snap_m, "corner_snap_m");
    c.Require(config.min_corner_angle_rad >= 0.0 && config.min_corner_angle_rad < 1.5,
              "min_corner_angle_rad", "must lie in [0, 1.5) rad");
    c.Positive(config.cluster_radius_m, "cluster_radius_m");
    c.AtLeast(config.min_cluster_points, 1, "min_cluster_points");
    c.Positive(config.max_cluster_extent_m, "max_cluster_extent_m");
    return c.Take();
}

std::vector<std::string> Validate(const PolygonConfig& config) {
    Checker c("");
    c.NonNegative(config.point_shadow_half_angle_rad, "point_shadow_half_angle_rad");
    c.Require(config.point_shadow_half_angle_rad < 0.2, "point_shadow_half_angle_rad",
              "must stay below 0.2 rad");
    c.Positive(config.min_line_distance_m, "min_line_distance_m");
    c.NonNegative(config.fan_margin_rad, "fan_margin_rad");
    c.Require(config.max_chord_angle_rad > 0.1 && config.max_chord_angle_rad < std::numbers::pi,
              "max_chord_angle_rad", "must lie in (0.1, pi) rad");
    c.Positive(config.chord_min_range_m, "chord_min_range_m");
    c.Positive(config.vertex_merge_m, "vertex_merge_m");
    c.NonNegative(config.min_area_m2, "min_area_m2");
    c.NonNegative(config.stray_return_depth_m, "stray_return_depth_m");
    c.NonNegative(config.max_end_extension_m, "max_end_extension_m");
    return c.Take();
}

std::vector<std::string> Validate(const UnionConfig& config) {
    Checker c("");
    c.Require(std::isfinite(config.scale_per_m) && config.scale_per_m >= 100.0 &&
                  config.scale_per_m <= 1e6,
              "scale_per_m", "must lie in [100, 1e6] units per metre");
    c.Positive(config.label_tolerance_m, "label_tolerance_m");
    c.Require(config.label_max_angle_rad > 0.0 && config.label_max_angle_rad < 0.5,
              "label_max_angle_rad", "must lie in (0, 0.5) rad");
    c.NonNegative(config.min_label_run_m, "min_label_run_m");
    c.NonNegative(config.clean_distance_m, "clean_distance_m");
    c.NonNegative(config.sliver_width_m, "sliver_width_m");
    c.NonNegative(config.min_island_area_m2, "min_island_area_m2");
    std::vector<std::string> errors = c.Take();
    if (std::isfinite(config.scale_per_m) && config.scale_per_m > 0.0 &&
        config.label_tolerance_m < 2.0 / config.scale_per_m) {
        errors.push_back("label_tolerance_m must be at least two integer units (2 / scale_per_m)");
    }
    if (config.label_tolerance_m < config.clean_distance_m) {
        errors.push_back("label_tolerance_m must be at least clean_distance_m");
    }
    return errors;
}

std::vector<std::string> Validate(const MappingConfig& config) {
    std::vector<std::string> errors;
    Append(errors, "slice.", Validate(config.slice));
    Append(errors, "lines.", Validate(config.lines));
    Append(errors, "polygon.", Validate(config.polygon));
    Append(errors, "merge.", Validate(config.merge));
    return errors;
}

}  // namespace ariadne::mapping
