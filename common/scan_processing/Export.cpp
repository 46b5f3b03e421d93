#include "scan_processing/Export.hpp"

#include <cstdio>
#include <fstream>
#include <system_error>

#include "scan_processing/ExportImage.hpp"
#include "scan_processing/ScanProcessor.hpp"

namespace ariadne::scan_processing {
namespace {

using nlohmann::json;

json Vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }
json Vec(const Eigen::Vector2d& v) { return json::array({v.x(), v.y()}); }

json SurfaceJson(const Surface& s, int id) {
    json outline = json::array();
    for (const auto& v : s.outline) outline.push_back(Vec(v));
    return {{"id", id},
            {"class", ToString(s.surface_class)},
            {"normal", Vec(s.normal)},
            {"offset_m", s.offset_m},
            {"centroid_m", Vec(s.centroid_m)},
            {"center_m", Vec(s.center_m)},
            {"major_axis", Vec(s.major_axis)},
            {"minor_axis", Vec(s.minor_axis)},
            {"half_extent_major_m", s.half_extent_major_m},
            {"half_extent_minor_m", s.half_extent_minor_m},
            {"z_min_m", s.z_min_m},
            {"z_max_m", s.z_max_m},
            {"area_m2", s.area_m2},
            {"rms_m", s.rms_m},
            {"num_points", s.num_points},
            {"num_lines", s.lines.size()},
            {"wall_group", s.wall_group},
            {"outline_m", outline}};
}

json GroupJson(const WallGroup& g, int id) {
    return {{"id", id},
            {"is_wall", g.is_wall},
            {"reason", g.reason},
            {"surfaces", g.surfaces},
            {"normal", Vec(g.normal)},
            {"offset_m", g.offset_m},
            {"length_m", g.Length()},
            {"height_m", g.Height()},
            {"z_min_m", g.z_min_m},
            {"z_max_m", g.z_max_m}};
}

json ObjectJson(const SegmentedObject& o, int id) {
    const json box = {{"center_xy_m", Vec(o.box.center_xy)},
                      {"half_extent_m", Vec(o.box.half_extent)},
                      {"yaw_rad", o.box.yaw_rad},
                      {"z_min_m", o.box.z_min_m},
                      {"z_max_m", o.box.z_max_m}};
    return {{"id", id},
            {"box", box},
            {"grounded", o.grounded},
            {"num_points", o.num_points},
            {"observed_z_min_m", o.observed_z_min_m},
            {"observed_z_max_m", o.observed_z_max_m},
            {"min_range_m", o.min_range_m},
            {"max_range_m", o.max_range_m},
            {"surfaces", o.surfaces}};
}

json FloorJson(const FloorEstimate& f) {
    return {{"found", f.found},
            {"applied", f.applied},
            {"note", f.note},
            {"normal_robot", Vec(f.normal_robot)},
            {"height_at_origin_m", f.height_at_origin_m},
            {"tilt_deg", f.tilt_deg},
            {"rms_m", f.rms_m},
            {"support_points", f.support_points},
            {"surfaces", f.surfaces}};
}

json StatsJson(const ScanProcessingResult& r) {
    const SegmentationStats& s = r.segmentation;
    return {{"cells", r.stats.cells},
            {"valid_returns", r.stats.valid_returns},
            {"non_finite_returns", r.stats.non_finite_returns},
            {"line_points", r.stats.line_points},
            {"surface_points", r.stats.surface_points},
            {"explained_by_surfaces", s.explained_by_surfaces},
            {"floor_band", s.floor_band},
            {"below_floor", s.below_floor},
            {"ceiling_band", s.ceiling_band},
            {"wall_band", s.wall_band},
            {"far_objects", s.far_objects},
            {"beyond_object_range", s.beyond_object_range},
            {"residual", s.residual},
            {"clusters", s.clusters},
            {"wall_clusters", s.wall_clusters},
            {"clutter_clusters", s.clutter_clusters},
            {"clutter_points", s.clutter_points},
            {"reduced_points", r.reduced_robot.size()},
            {"reduction_voxel_m", r.reduced_robot.voxel_size_m}};
}

}  // namespace

nlohmann::json ToJson(const ScanProcessingResult& r, const ExportConfig& config) {
    json out = {{"format", "ariadne.segment/1"},
                {"frame", "level"},
                {"ok", r.ok},
                {"errors", r.errors},
                {"warnings", r.warnings},
                {"objects_note", r.objects_note}};
    json T = json::array();
    for (int row = 0; row < 4; ++row) {
        for (int col = 0; col < 4; ++col) T.push_back(r.floor.T_level_robot.matrix()(row, col));
    }
    out["T_level_robot_row_major"] = T;
    out["scanner_level_m"] = Vec(r.scanner_level);
    out["statistics"] = StatsJson(r);
    out["floor"] = FloorJson(r.floor);
    out["ceiling"] = {{"found", r.classification.ceiling_found},
                      {"z_m", r.classification.ceiling_z_m},
                      {"assumed", r.classification.ceiling_assumed}};
    out["surfaces"] = json::array();
    for (std::size_t i = 0; i < r.surfaces.size(); ++i)
        out["surfaces"].push_back(SurfaceJson(r.surfaces[i], int(i)));
    out["vertical_groups"] = json::array();
    for (std::size_t i = 0; i < r.classification.groups.size(); ++i) {
        out["vertical_groups"].push_back(GroupJson(r.classification.groups[i], int(i)));
    }
    out["objects"] = json::array();
    for (std::size_t i = 0; i < r.objects.size(); ++i)
        out["objects"].push_back(ObjectJson(r.objects[i], int(i)));
    if (config.include_lines) {
        out["lines"] = json::array();
        for (const SliceLine& l : r.lines) {
            out["lines"].push_back({{"slice", l.slice},
                                    {"first_ray", l.first_ray},
                                    {"last_ray", l.last_ray},
                                    {"num_points", l.num_points},
                                    {"start_m", Vec(l.start)},
                                    {"end_m", Vec(l.end)},
                                    {"rms_m", l.rms_m},
                                    {"surface", l.surface}});
        }
    }
    return out;
}

ExportResult WriteOutputs(const ScanProcessingResult& result, const std::filesystem::path& out_dir,
                          const ExportConfig& config) {
    ExportResult out;
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec || !std::filesystem::is_directory(out_dir)) {
        out.errors.push_back("cannot create output folder " + out_dir.string() + ": " +
                             (ec ? ec.message() : std::string("a file of that name exists")));
        return out;
    }
    const std::filesystem::path json_path = out_dir / "segment.json";
    {
        std::ofstream file(json_path);
        file << ToJson(result, config).dump(1) << '\n';
        if (!file)
            out.errors.push_back("cannot write " + json_path.string());
        else
            out.files.push_back(json_path);
    }
    const std::filesystem::path png_path = out_dir / "segment.png";
    const std::string image_error = WriteFigure(result, png_path, config);
    if (!image_error.empty())
        out.errors.push_back(image_error);
    else
        out.files.push_back(png_path);
    out.ok = out.errors.empty();
    return out;
}

std::vector<std::string> Summarize(const ScanProcessingResult& r) {
    std::vector<std::string> lines;
    char buf[256];
    if (!r.ok) {
        for (const auto& e : r.errors) lines.push_back("error: " + e);
        return lines;
    }
    std::snprintf(buf, sizeof buf, "%zu valid returns in %zu cells, %zu lines, %zu surfaces",
                  r.stats.valid_returns, r.stats.cells, r.lines.size(), r.surfaces.size());
    lines.emplace_back(buf);
    if (r.floor.found) {
        std::snprintf(buf, sizeof buf,
                      "floor: %d points, tilt %.2f deg, %.3f m under the robot origin%s",
                      r.floor.support_points, r.floor.tilt_deg, -r.floor.height_at_origin_m,
                      r.floor.applied ? " (levelled)" : "");
    } else {
        std::snprintf(buf, sizeof buf, "floor: not found (%s)", r.floor.note.c_str());
    }
    lines.emplace_back(buf);
    int walls = 0;
    for (const WallGroup& g : r.classification.groups) walls += g.is_wall ? 1 : 0;
    std::snprintf(buf, sizeof buf, "ceiling: %s; walls: %d",
                  r.classification.ceiling_found
                      ? (std::to_string(r.classification.ceiling_z_m) +
                         (r.classification.ceiling_assumed ? " m (assumed)" : " m"))
                            .c_str()
                      : "not found",
                  walls);
    lines.emplace_back(buf);
    std::snprintf(buf, sizeof buf, "objects: %zu%s%s", r.objects.size(),
                  r.objects_note.empty() ? "" : " - ", r.objects_note.c_str());
    lines.emplace_back(buf);
    for (const auto& w : r.warnings) lines.push_back("warning: " + w);
    return lines;
}

namespace {

SegmentReport Report(ScanProcessingResult result, const std::filesystem::path& out_dir,
                     const ExportConfig& export_config) {
    SegmentReport report;
    report.result = std::move(result);
    report.files = WriteOutputs(report.result, out_dir, export_config);
    report.summary = Summarize(report.result);
    for (const auto& f : report.files.files) report.summary.push_back("wrote " + f.string());
    for (const auto& e : report.files.errors) report.summary.push_back("error: " + e);
    report.ok = report.result.ok && report.files.ok;
    return report;
}

}  // namespace

SegmentReport RunSegment(const geometry::Scan3D& scan, const std::filesystem::path& out_dir,
                         const ScanProcessingConfig& config, const ExportConfig& export_config) {
    return Report(ProcessScan(scan, config), out_dir, export_config);
}

SegmentReport RunSegment(const geometry::PointCloud& cloud_robot,
                         const geometry::ScannerGeometry& geometry,
                         const std::filesystem::path& out_dir, const ScanProcessingConfig& config,
                         const ExportConfig& export_config) {
    return Report(ProcessCloud(cloud_robot, geometry, config), out_dir, export_config);
}

}  // namespace ariadne::scan_processing
