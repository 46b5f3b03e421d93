#include "scan_processing/ScanProcessingConfig.hpp"

#include <cmath>

namespace ariadne::scan_processing {
namespace {

class Checker {
  public:
    explicit Checker(std::vector<std::string>& errors) : errors_(errors) {}

    void Positive(double value, const char* field) {
        if (!(std::isfinite(value) && value > 0.0))
            errors_.push_back(std::string(field) + " must be > 0");
    }
    void NonNegative(double value, const char* field) {
        if (!(std::isfinite(value) && value >= 0.0)) {
            errors_.push_back(std::string(field) + " must be >= 0");
        }
    }
    void Angle(double value_deg, double max_deg, const char* field) {
        if (!(std::isfinite(value_deg) && value_deg > 0.0 && value_deg < max_deg)) {
            errors_.push_back(std::string(field) + " must be in (0, " + std::to_string(max_deg) +
                              ") deg");
        }
    }
    void Fraction(double value, const char* field) {
        if (!(std::isfinite(value) && value >= 0.0 && value <= 1.0))
            errors_.push_back(std::string(field) + " must be in [0, 1]");
    }
    void NaNOrAtLeast(double value, double min, const char* field, const char* min_field) {
        if (!std::isnan(value) && !(std::isfinite(value) && value >= min)) {
            errors_.push_back(std::string(field) + " must be NaN (none) or >= " + min_field);
        }
    }
    void AtLeast(int value, int min, const char* field) {
        if (value < min)
            errors_.push_back(std::string(field) + " must be >= " + std::to_string(min));
    }

  private:
    std::vector<std::string>& errors_;
};

void CheckLines(const LineDetectionConfig& c, Checker& check) {
    check.NonNegative(c.range_noise_m, "lines.range_noise_m");
    check.Angle(c.breakpoint_incidence_deg, 90.0, "lines.breakpoint_incidence_deg");
    check.AtLeast(c.max_missing_rays, 0, "lines.max_missing_rays");
    check.Positive(c.split_distance_m, "lines.split_distance_m");
    check.NonNegative(c.split_distance_per_m, "lines.split_distance_per_m");
    check.AtLeast(c.min_points, 2, "lines.min_points");
    check.NonNegative(c.min_length_m, "lines.min_length_m");
}

void CheckSurfaces(const SurfaceMergeConfig& c, Checker& check) {
    check.Positive(c.plane_rms_m, "surfaces.plane_rms_m");
    check.NonNegative(c.plane_rms_per_m, "surfaces.plane_rms_per_m");
    check.Positive(c.endpoint_distance_factor, "surfaces.endpoint_distance_factor");
    check.NonNegative(c.adjacency_m, "surfaces.adjacency_m");
    check.NonNegative(c.adjacency_spacing_factor, "surfaces.adjacency_spacing_factor");
    check.Angle(c.min_incidence_deg, 90.0, "surfaces.min_incidence_deg");
    check.AtLeast(c.max_slice_gap, 0, "surfaces.max_slice_gap");
    check.AtLeast(c.min_ray_overlap, 1, "surfaces.min_ray_overlap");
    check.Angle(c.max_line_angle_deg, 90.0, "surfaces.max_line_angle_deg");
    check.AtLeast(c.min_lines, 1, "surfaces.min_lines");
}

void CheckLevelling(const LevellingConfig& c, Checker& check) {
    check.Angle(c.max_tilt_deg, 45.0, "levelling.max_tilt_deg");
    check.Positive(c.search_band_m, "levelling.search_band_m");
    check.AtLeast(c.min_points, 3, "levelling.min_points");
    check.Angle(c.consistency_angle_deg, 45.0, "levelling.consistency_angle_deg");
    check.Positive(c.consistency_distance_m, "levelling.consistency_distance_m");
}

void CheckClassification(const ClassificationConfig& c, Checker& check) {
    check.Angle(c.horizontal_tolerance_deg, 45.0, "classification.horizontal_tolerance_deg");
    check.Angle(c.vertical_tolerance_deg, 45.0, "classification.vertical_tolerance_deg");
    check.Positive(c.floor_max_abs_z_m, "classification.floor_max_abs_z_m");
    check.Positive(c.ceiling_min_z_m, "classification.ceiling_min_z_m");
    check.Angle(c.coplanar_angle_deg, 45.0, "classification.coplanar_angle_deg");
    check.Positive(c.coplanar_distance_m, "classification.coplanar_distance_m");
    check.NonNegative(c.wall_ceiling_gap_m, "classification.wall_ceiling_gap_m");
    check.Positive(c.wall_min_height_m, "classification.wall_min_height_m");
    check.Positive(c.wall_min_top_m, "classification.wall_min_top_m");
    check.Positive(c.wall_min_height_tall_m, "classification.wall_min_height_tall_m");
    check.Positive(c.wall_min_length_m, "classification.wall_min_length_m");
    check.Positive(c.wall_long_min_top_m, "classification.wall_long_min_top_m");
    check.Positive(c.wall_min_width_m, "classification.wall_min_width_m");
    check.Positive(c.wall_long_ceiling_gap_m, "classification.wall_long_ceiling_gap_m");
    check.Positive(c.wall_fov_min_top_m, "classification.wall_fov_min_top_m");
    check.AtLeast(c.fov_top_slices, 1, "classification.fov_top_slices");
    check.Positive(c.wall_fov_top_gap_m, "classification.wall_fov_top_gap_m");
    check.NaNOrAtLeast(c.assumed_ceiling_z_m, c.ceiling_min_z_m, "classification.assumed_ceiling_z_m",
                       "classification.ceiling_min_z_m");}

void CheckSegmentation(const SegmentationConfig& c, Checker& check) {
    check.NonNegative(c.floor_band_m, "segmentation.floor_band_m");
    check.Angle(c.floor_max_slope_deg, 45.0, "segmentation.floor_max_slope_deg");
    check.NonNegative(c.floor_step_m, "segmentation.floor_step_m");
    check.NonNegative(c.floor_max_grow_z_m, "segmentation.floor_max_grow_z_m");
    check.Positive(c.floor_max_grow_run_m, "segmentation.floor_max_grow_run_m");
    check.NonNegative(c.ceiling_band_m, "segmentation.ceiling_band_m");
    check.NonNegative(c.wall_band_front_m, "segmentation.wall_band_front_m");
    check.NonNegative(c.wall_band_back_m, "segmentation.wall_band_back_m");
    check.NonNegative(c.wall_band_margin_m, "segmentation.wall_band_margin_m");
    check.Positive(c.link_distance_m, "segmentation.link_distance_m");
    check.NonNegative(c.link_spacing_factor, "segmentation.link_spacing_factor");
    check.Angle(c.link_min_angle_deg, 90.0, "segmentation.link_min_angle_deg");
    check.Positive(c.link_max_distance_m, "segmentation.link_max_distance_m");
    check.AtLeast(c.min_object_points, 1, "segmentation.min_object_points");
    check.Positive(c.wall_cluster_rms_m, "segmentation.wall_cluster_rms_m");
    check.Positive(c.occluder_step_m, "segmentation.occluder_step_m");
    check.Fraction(c.wall_max_own_edge_fraction, "segmentation.wall_max_own_edge_fraction");
    check.NonNegative(c.extend_to_floor_below_m, "segmentation.extend_to_floor_below_m");
    check.Positive(c.footprint_cell_m, "segmentation.footprint_cell_m");
    check.NonNegative(c.max_shadow_extension_m, "segmentation.max_shadow_extension_m");
    check.NonNegative(c.max_edge_extension_m, "segmentation.max_edge_extension_m");
    check.NonNegative(c.box_margin_m, "segmentation.box_margin_m");
    check.Positive(c.max_object_range_m, "segmentation.max_object_range_m");
}

}  // namespace

std::vector<std::string> Validate(const ScanProcessingConfig& config) {
    std::vector<std::string> errors;
    Checker check(errors);
    CheckLines(config.lines, check);
    CheckSurfaces(config.surfaces, check);
    CheckLevelling(config.levelling, check);
    CheckClassification(config.classification, check);
    CheckSegmentation(config.segmentation, check);
    check.NonNegative(config.reduction.voxel_size_m, "reduction.voxel_size_m");
    return errors;
}

}  // namespace ariadne::scan_processing
