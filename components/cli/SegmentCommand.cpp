#include "SegmentCommand.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "CliContext.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Pose2.hpp"
#include "io/ReadPointCloud.hpp"
#include "io/RecordedScan.hpp"
#include "io/ScanGrid.hpp"
#include "io/UosReader.hpp"
#include "laser_sim/LaserSimConfigLoader.hpp"
#include "scan_processing/Export.hpp"

namespace ariadne::components::cli {
namespace {

struct SegmentOptions {
    std::string scan_file;
    std::string out_dir = "ariadne-out/segment";
    std::string config_file;      // scanner YAML (geometry of Ariadne's scanner)
    std::vector<double> pose;     // X,Y,YAW_DEG of a world-frame PLY cloud
    double origin_height_m = 0.0;  // recording origin above the floor (headerless uos)
    std::string grid;              // "WxH" (--grid): the grid of a uos file without a header
};

[[noreturn]] void Fail(const std::string& message) {
    std::fprintf(stderr, "ariadne segment: error: %s\n", message.c_str());
    throw ariadne::cli::CommandExit{2};
}

std::string Extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

geometry::ScannerGeometry LoadGeometry(const SegmentOptions& o) {
    if (o.config_file.empty()) return {};
    const auto loaded = laser_sim::LoadLaserSimConfigFile(o.config_file);
    if (!loaded.ok()) Fail("--config: " + loaded.ErrorText());
    return loaded.config.geometry;
}

// A uos file `ariadne scan` wrote: its "W x H" cells are the cells of Ariadne's scanner in
// order, with the points in the robot frame and invalid cells at (0, 0, 0).
geometry::Scan3D FromAriadneUos(const io::UosScan& uos, geometry::ScannerGeometry g,
                                const std::string& file) {
    g.points_per_slice = uos.grid_width;
    g.slices = uos.grid_height;
    if (const auto errors = geometry::Validate(g); !errors.empty()) {
        Fail(file + ": header grid " + std::to_string(uos.grid_width) + " x " +
             std::to_string(uos.grid_height) + " is not a scanner grid: " + errors.front());
    }
    geometry::Scan3D scan = geometry::MakeEmptyScan(g);
    if (uos.cloud_scan.size() != scan.CellCount()) {
        Fail(file + ": " + std::to_string(uos.cloud_scan.size()) + " points do not fill its " +
             std::to_string(g.points_per_slice) + " x " + std::to_string(g.slices) + " header grid");
    }
    scan.cell_points_robot.resize(scan.CellCount());
    for (int s = 0; s < g.slices; ++s) {
        const Eigen::Vector3d origin =
            geometry::RayOriginInRobot(g, scan.slice_pitch_rad[static_cast<std::size_t>(s)]);
        for (int p = 0; p < g.points_per_slice; ++p) {
            const std::size_t i = scan.Index(s, p);
            const Eigen::Vector3d& q = uos.cloud_scan.points[i];
            scan.cell_points_robot[i] = q.cast<float>();
            scan.valid[i] = q.isZero() ? 0 : 1;
            scan.range_m[i] = static_cast<float>((q - origin).norm());
            if (uos.cloud_scan.HasReflectance()) scan.reflectance[i] = uos.cloud_scan.reflectance[i];
        }
    }
    return scan;
}

// --grid, parsed; an unset grid (0 x 0) when the option was not given.
io::ScanGridParse GivenGrid(const SegmentOptions& o) {
    if (o.grid.empty()) return {};
    io::ScanGridParse grid = io::ParseScanGrid(o.grid);
    if (!grid.ok()) Fail("--grid: " + grid.error);
    return grid;
}

// Checks --grid against what the file says about its grid, where that can be checked: the
// "W x H" header must be the same grid, and a file without one must hold exactly W * H points.
// Without --grid, a headerless file needs a grid the azimuth resets reveal.
void CheckGrid(const io::UosScan& uos, const io::ScanGridParse& grid, const SegmentOptions& o) {
    const std::size_t n = uos.cloud_scan.size();
    if (grid.Cells() == 0) {
        if (uos.grid_width > 0 || io::InferPointsPerSlice(uos.cloud_scan.points) > 0) return;
        Fail(o.scan_file + ": cannot infer the scan grid from " + std::to_string(n) +
             " points (no \"W x H\" header, azimuth resets not evenly spaced): give it with "
             "--grid POINTSxSLICES (e.g. --grid 181x256)");
    }
    const std::string given = "--grid " + o.grid + ": ";
    if (uos.grid_width > 0 &&
        (uos.grid_width != grid.points_per_slice || uos.grid_height != grid.slices)) {
        Fail(given + o.scan_file + " says it is a " +
             io::GridText(uos.grid_width, uos.grid_height) + " grid (its header), not " +
             io::GridText(grid.points_per_slice, grid.slices));
    }
    if (n != grid.Cells()) {
        Fail(given + o.scan_file + " holds " + std::to_string(n) + " points, not the " +
             std::to_string(grid.Cells()) + " cells of a " +
             io::GridText(grid.points_per_slice, grid.slices) +
             " grid (an organised file keeps one line per cell, invalid ones included)");
    }
}

scan_processing::SegmentReport SegmentUos(const SegmentOptions& o) {
    const io::ScanGridParse grid = GivenGrid(o);
    const io::UosScan uos = io::ReadUosScan(o.scan_file);
    if (!uos.ok()) Fail(uos.error);
    CheckGrid(uos, grid, o);
    if (uos.grid_width > 0) {
        return scan_processing::RunSegment(FromAriadneUos(uos, LoadGeometry(o), o.scan_file),
                                           o.out_dir);
    }
    io::RecordedScanConfig recorded;
    recorded.origin_height_m = o.origin_height_m;
    recorded.points_per_slice = grid.points_per_slice;
    recorded.slices = grid.slices;
    const io::RecordedScan scan = io::ToRecordedScan(uos, o.scan_file, recorded);
    if (!scan.ok()) Fail(scan.error);
    return scan_processing::RunSegment(scan.scan, o.out_dir);
}

scan_processing::SegmentReport SegmentCloud(const SegmentOptions& o) {
    const io::CloudReadResult read = io::ReadPointCloud(o.scan_file);
    if (!read.ok()) Fail(read.error);
    geometry::PointCloud cloud_robot = read.cloud;
    if (o.pose.size() == 3) {
        const geometry::Pose2 T_world_robot{o.pose[0], o.pose[1], geometry::DegToRad(o.pose[2])};
        cloud_robot =
            geometry::TransformCloud(geometry::ToIsometry3(T_world_robot).inverse(), read.cloud);
    }
    return scan_processing::RunSegment(cloud_robot, LoadGeometry(o), o.out_dir);
}

// All processing lives in scan_processing::RunSegment; this reads the file and reports.
int Run(const SegmentOptions& o) {
    const std::filesystem::path path(o.scan_file);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        Fail("SCAN_FILE '" + o.scan_file + "' does not exist or is not a file");
    const std::string ext = Extension(path);
    if (ext != ".3d" && !o.grid.empty()) {
        Fail("--grid is for uos .3d files; a " + ext +
             " cloud is binned into the scanner geometry (--config)");
    }
    const scan_processing::SegmentReport report =
        ext == ".3d" ? SegmentUos(o) : SegmentCloud(o);
    for (const std::string& line : report.summary) std::printf("%s\n", line.c_str());
    return report.ok ? 0 : 1;
}

}  // namespace

void RegisterSegment(CLI::App& app) {
    auto options = std::make_shared<SegmentOptions>();
    CLI::App* command = app.add_subcommand(
        "segment", "lines, surfaces and object boxes of one scan file, written as JSON and PNG");
    command->add_option("SCAN_FILE", options->scan_file,
                        "scan: uos .3d (+ .pose) as `ariadne scan --uos` writes, a 3DTK uos "
                        "recording, or a PLY/PCD/VTK cloud of one scan")
        ->required();
    command->add_option("--out", options->out_dir, "output folder (created)")
        ->capture_default_str();
    command->add_option("--config", options->config_file,
                        "scanner YAML (deploy/config/scanner.yaml) for Ariadne scans; default: "
                        "the built-in geometry");
    command->add_option("--pose", options->pose,
                        "X,Y,YAW_DEG: the cloud is in the world frame and the robot stood here "
                        "(m, m, deg); default: the cloud is in the robot frame (not for .3d)")
        ->delimiter(',')
        ->expected(3);
    command->add_option("--origin-height", options->origin_height_m,
                        "3DTK recordings: height of the recording origin above the floor, m")
        ->capture_default_str();
    command->add_option("--grid", options->grid,
                        "POINTSxSLICES (e.g. 181x256, as explore --resolution): the grid of a "
                        "uos .3d without a \"W x H\" header whose grid cannot be inferred; "
                        "checked against the header and the point count");
    command->callback([options] {
        if (const int code = Run(*options); code != 0) throw ariadne::cli::CommandExit{code};
    });
}

}  // namespace ariadne::components::cli
