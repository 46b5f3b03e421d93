#include "scan_processing/ScanProcessor.hpp"

#include <cmath>
#include <limits>

#include "scan_processing/OrganiseCloud.hpp"

namespace ariadne::scan_processing {
namespace {

void CheckSize(std::size_t size, std::size_t cells, const geometry::Scan3D& scan, const char* field,
               std::vector<std::string>& errors) {
    if (size == cells) return;
    errors.push_back(std::string("scan.") + field + " has " + std::to_string(size) +
                     " values for a " + std::to_string(scan.geometry.slices) + " x " +
                     std::to_string(scan.geometry.points_per_slice) + " grid");
}

// Lines, surface moments and the scanner position move into the level frame.
void Level(const Eigen::Isometry3d& T, std::vector<SliceLine>& lines,
           std::vector<MergedSurface>& surfaces) {
    for (SliceLine& line : lines) {
        line.start = T * line.start;
        line.end = T * line.end;
        line.moments = geometry::TransformMoments(T, line.moments);
    }
    for (MergedSurface& s : surfaces) s.moments = geometry::TransformMoments(T, s.moments);
}

}  // namespace

std::vector<std::string> ValidateScanStructure(const geometry::Scan3D& scan) {
    std::vector<std::string> errors;
    for (const std::string& e : geometry::Validate(scan.geometry))
        errors.push_back("scan.geometry: " + e);
    if (!errors.empty()) return errors;
    const std::size_t cells = scan.CellCount();
    if (scan.slice_pitch_rad.size() != static_cast<std::size_t>(scan.geometry.slices)) {
        errors.push_back("scan.slice_pitch_rad has " + std::to_string(scan.slice_pitch_rad.size()) +
                         " values for " + std::to_string(scan.geometry.slices) + " slices");
    }
    CheckSize(scan.range_m.size(), cells, scan, "range_m", errors);
    CheckSize(scan.valid.size(), cells, scan, "valid", errors);
    if (!scan.cell_points_robot.empty())
        CheckSize(scan.cell_points_robot.size(), cells, scan, "cell_points_robot", errors);
    for (std::size_t s = 0; s < scan.slice_pitch_rad.size() && errors.empty(); ++s) {
        if (!std::isfinite(scan.slice_pitch_rad[s])) {
            errors.push_back("scan.slice_pitch_rad[" + std::to_string(s) + "] is not finite");
        }
    }
    return errors;
}

ScanProcessor::ScanProcessor(const ScanProcessingConfig& config) : config_(config) {}

std::vector<std::string> ScanProcessor::Begin(const geometry::Scan3D& scan) {
    rays_.reset();
    std::vector<std::string> errors = ValidateScanStructure(scan);
    if (!errors.empty()) return errors;
    rays_.emplace(scan.geometry);
    detector_ = std::make_unique<SliceLineDetector>(config_.lines, rays_->AzimuthStepRad());
    merger_ = std::make_unique<SurfaceMerger>(config_.surfaces, rays_->PitchStepRad());
    cell_points_.assign(scan.CellCount(),
                        Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
    cell_line_.assign(scan.CellCount(), -1);
    lines_so_far_ = 0;
    last_slice_ = -1;
    stats_ = ScanStatistics{};
    stats_.cells = scan.CellCount();
    warnings_.clear();
    return errors;
}

void ScanProcessor::AddSlice(const geometry::Scan3D& scan, int slice) {
    if (!rays_ || slice <= last_slice_ || slice >= rays_->Slices() ||
        scan.CellCount() != cell_points_.size()) {
        warnings_.push_back("slice " + std::to_string(slice) +
                            " ignored (not started, out of order or out of range)");
        return;
    }
    rays_->SetSlicePitch(slice, scan.slice_pitch_rad[static_cast<std::size_t>(slice)]);
    const SliceProfile profile = rays_->ExtractSlice(scan, slice);
    stats_.non_finite_returns += static_cast<std::size_t>(profile.non_finite);
    stats_.valid_returns += profile.points.size();
    for (const ProfilePoint& point : profile.points) {
        cell_points_[scan.Index(slice, point.ray)] = point.p_robot.cast<float>();
    }
    const std::vector<SliceLine> lines = detector_->Detect(profile);
    std::size_t k = 0;  // lines and profile points are both in ray order
    for (const ProfilePoint& point : profile.points) {
        while (k < lines.size() && lines[k].last_ray < point.ray) ++k;
        if (k < lines.size() && lines[k].first_ray <= point.ray) {
            cell_line_[scan.Index(slice, point.ray)] = lines_so_far_ + static_cast<int>(k);
            ++stats_.line_points;
        }
    }
    lines_so_far_ += static_cast<int>(lines.size());
    merger_->AddSlice(slice, lines, profile.origin_robot);
    last_slice_ = slice;
}

void ScanProcessor::BuildSurfaces(const geometry::Scan3D& scan, ScanProcessingResult& result) {
    SurfaceMergeResult merged = merger_->Finish();
    const Eigen::Vector3d viewpoint_robot = geometry::RayOriginInRobot(scan.geometry, 0.0);
    result.floor = EstimateFloor(merged.surfaces, viewpoint_robot, config_.levelling);
    if (!result.floor.note.empty()) result.warnings.push_back("floor: " + result.floor.note);
    Level(result.floor.T_level_robot, merged.lines, merged.surfaces);
    result.scanner_level = result.floor.T_level_robot * viewpoint_robot;
    result.surfaces.reserve(merged.surfaces.size());
    for (const MergedSurface& m : merged.surfaces) {
        result.surfaces.push_back(DescribeSurface(m, merged.lines, result.scanner_level,
                                                  config_.classification.vertical_tolerance_deg));
    }
    result.lines = std::move(merged.lines);
    for (const SliceLine& line : result.lines) {
        if (line.surface >= 0)
            result.stats.surface_points += static_cast<std::size_t>(line.num_points);
    }
    result.classification = ClassifySurfaces(
        result.surfaces, MakeFieldOfViewTop(*rays_, result.floor.T_level_robot),
        config_.classification);
}

ScanProcessingResult ScanProcessor::Finish(const geometry::Scan3D& scan) {
    ScanProcessingResult result;
    if (!rays_ || scan.CellCount() != cell_points_.size()) {
        result.errors.push_back("ScanProcessor::Finish without a successful Begin for this scan");
        return result;
    }
    result.ok = true;
    result.stats = stats_;
    result.warnings = warnings_;
    if (stats_.non_finite_returns > 0) {
        result.warnings.push_back(
            std::to_string(stats_.non_finite_returns) +
            " cells flagged valid held NaN or infinite values and were dropped");
    }
    BuildSurfaces(scan, result);
    const SegmentationInput input{*rays_,
                                  result.floor.T_level_robot,
                                  cell_points_,
                                  cell_line_,
                                  result.lines,
                                  result.surfaces,
                                  result.classification,
                                  config_.classification};
    SegmentationResult segmentation = SegmentObjects(input, config_.segmentation);
    result.objects = std::move(segmentation.objects);
    result.far_objects = std::move(segmentation.far_objects);
    result.segmentation = segmentation.stats;
    result.objects_note =
        stats_.valid_returns == 0 ? "the scan holds no valid returns" : segmentation.note;
    result.reduced_robot = VoxelReduce(cell_points_, config_.reduction.voxel_size_m);
    rays_.reset();
    return result;
}

ScanProcessingResult ProcessScan(const geometry::Scan3D& scan, const ScanProcessingConfig& config) {
    ScanProcessingResult result;
    for (const std::string& e : Validate(config)) result.errors.push_back("config: " + e);
    if (!result.errors.empty()) return result;
    ScanProcessor processor(config);
    result.errors = processor.Begin(scan);
    if (!result.errors.empty()) {
        result.objects_note = "input rejected: " + result.errors.front();
        return result;
    }
    for (int s = 0; s < scan.geometry.slices; ++s) processor.AddSlice(scan, s);
    return processor.Finish(scan);
}

ScanProcessingResult ProcessCloud(const geometry::PointCloud& cloud_robot,
                                  const geometry::ScannerGeometry& geometry,
                                  const ScanProcessingConfig& config) {
    ScanProcessingResult result;
    for (const std::string& e : geometry::Validate(geometry))
        result.errors.push_back("geometry: " + e);
    if (!result.errors.empty()) {
        result.objects_note = "input rejected: " + result.errors.front();
        return result;
    }
    const OrganisedCloud organised = OrganiseCloud(cloud_robot, geometry);
    result = ProcessScan(organised.scan, config);
    if (organised.non_finite > 0) {
        result.warnings.push_back(std::to_string(organised.non_finite) +
                                  " cloud points were NaN or infinite");
    }
    if (organised.outside_field_of_view > 0) {
        result.warnings.push_back(std::to_string(organised.outside_field_of_view) +
                                  " cloud points lie outside the scanner's field of view or range");
    }
    if (organised.hidden > 0) {
        result.warnings.push_back(std::to_string(organised.hidden) +
                                  " cloud points shared a grid cell with a nearer one");
    }
    return result;
}

}  // namespace ariadne::scan_processing
