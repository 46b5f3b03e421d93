#include "mission/OutputWriters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <system_error>

#include <opencv2/core.hpp>

#include "io/UosWriter.hpp"
#include "mapping/MapPicture.hpp"

namespace ariadne::mission {

namespace {

std::string Failed(const std::filesystem::path& path) {
    return "cannot write " + path.string();
}

}  // namespace

std::string PrepareOutputDir(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir / "scans", ec);
    if (!ec) std::filesystem::create_directories(dir / "images", ec);
    if (ec) return "output folder " + dir.string() + ": " + ec.message();
    const std::filesystem::path probe = dir / ".ariadne-write-test";
    {
        std::ofstream out(probe);
        if (!(out << "ok")) return "output folder " + dir.string() + " is not writable";
    }
    std::filesystem::remove(probe, ec);
    return {};
}

std::string WriteReport(const std::filesystem::path& path, const MissionRecord& record) {
    std::ofstream out(path);
    out << ReportToJson(record).dump(1) << "\n";
    return out ? std::string() : Failed(path);
}

std::string WritePly(const std::filesystem::path& path, const geometry::PointCloud& cloud) {
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\ncomment ariadne map frame, metres\n"
        << "element vertex " << cloud.points.size() << "\n"
        << "property float x\nproperty float y\nproperty float z\nproperty float reflectance\n"
        << "end_header\n";
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
        const float v[4] = {static_cast<float>(cloud.points[i].x()),
                            static_cast<float>(cloud.points[i].y()),
                            static_cast<float>(cloud.points[i].z()),
                            i < cloud.reflectance.size() ? cloud.reflectance[i] : 0.0F};
        out.write(reinterpret_cast<const char*>(v), sizeof(v));  // x86-64: little endian
    }
    return out ? std::string() : Failed(path);
}

std::string WriteUosScan(const std::filesystem::path& dir, std::size_t index,
                         const geometry::Scan3D& scan, const geometry::Pose2& T_odom_robot,
                         const geometry::Pose2& T_map_robot) {
    // The .3d keeps the organised grid (io::WriteUos3d: "W x H" header, invalid cells "0 0 0"),
    // so that `ariadne segment` and the replay sensor read the scan back cell for cell.
    const int i = static_cast<int>(index);
    for (const io::WriteResult& r :
         {io::WriteUos3d(io::UosScanPath(dir, i), scan),
          io::WriteUosPose(io::UosPosePath(dir, i), geometry::ToIsometry3(T_odom_robot)),
          io::WriteUosFrames(io::UosFramesPath(dir, i), {geometry::ToIsometry3(T_map_robot)},
                             {2})}) {
        if (!r.ok()) return r.error;
    }
    return {};
}

std::string WriteTrajectoryCsv(const std::filesystem::path& path,
                               const std::vector<TrajectorySample>& trajectory) {
    std::ofstream out(path);
    out << "stamp_s,true_x_m,true_y_m,true_yaw_rad,odom_x_m,odom_y_m,odom_yaw_rad,"
           "corrected_x_m,corrected_y_m,corrected_yaw_rad\n";
    for (const TrajectorySample& s : trajectory) {
        out << s.stamp_s;
        for (const geometry::Pose2* p : {&s.T_world_robot, &s.T_odom_robot, &s.T_map_robot}) {
            out << ',' << p->x_m << ',' << p->y_m << ',' << p->yaw_rad;
        }
        out << '\n';
    }
    return out ? std::string() : Failed(path);
}

std::string WriteReflectancePng(const std::filesystem::path& path, const geometry::Scan3D& scan) {
    const int rows = scan.geometry.slices, cols = scan.geometry.points_per_slice;
    cv::Mat image(rows, cols, CV_8UC1, cv::Scalar(0));
    for (int s = 0; s < rows; ++s) {
        for (int p = 0; p < cols; ++p) {
            const std::size_t c = scan.Index(s, p);
            if (c >= scan.valid.size() || !scan.valid[c]) continue;
            const float r = std::clamp(scan.reflectance[c], 0.0F, 1.0F);
            image.at<std::uint8_t>(rows - 1 - s, cols - 1 - p) =
                static_cast<std::uint8_t>(std::lround(255.0F * r));
        }
    }
    return mapping::WritePng(path, image);
}

std::string WriteMapPng(const std::filesystem::path& path, const mapping::MapSnapshot& map,
                        const std::vector<TrajectorySample>& trajectory,
                        const std::vector<geometry::OrientedBox>& boxes) {
    if (map.slices.empty()) return "map.png: the map has no slice";
    mapping::PictureOverlay overlay;
    Eigen::Vector2d last(1e300, 1e300);
    for (const TrajectorySample& s : trajectory) {
        const Eigen::Vector2d p = s.T_world_robot.Translation();
        if ((p - last).norm() >= 0.1) overlay.points_m.push_back(last = p);
    }
    for (const geometry::OrientedBox& box : boxes) {
        const auto corners = geometry::FootprintCorners(box);
        for (std::size_t i = 0; i < corners.size(); ++i) {
            mapping::DetectedLine line;
            line.a_m = corners[i];
            line.b_m = corners[(i + 1) % corners.size()];
            overlay.lines.push_back(line);
        }
    }
    mapping::PictureOptions options;
    options.pixels_per_m = 40.0;
    options.max_size_px = 2400;
    return mapping::WritePng(path,
                             mapping::RenderImage(map.slices.front(), map.viewpoints, options,
                                                  overlay));
}

}  // namespace ariadne::mission

#include "mapping/GeoJson.hpp"
#include "planning/BoxesJson.hpp"

namespace ariadne::mission {

std::vector<std::string> WriteScanOutputs(const std::filesystem::path& dir, std::size_t index,
                                          const geometry::Scan3D& scan,
                                          const geometry::Pose2& T_odom_robot,
                                          const geometry::Pose2& T_map_robot) {
    char name[32];
    std::snprintf(name, sizeof(name), "scan%03zu.png", index);
    std::vector<std::string> errors;
    for (std::string e : {WriteUosScan(dir / "scans", index, scan, T_odom_robot, T_map_robot),
                          WriteReflectancePng(dir / "images" / name, scan)}) {
        if (!e.empty()) errors.push_back(std::move(e));
    }
    return errors;
}

std::vector<std::string> WriteFinalOutputs(const std::filesystem::path& dir,
                                           const MissionRecord& record,
                                           const mapping::MapSnapshot& map,
                                           const std::vector<geometry::OrientedBox>& boxes,
                                           const geometry::PointCloud& cloud_map) {
    std::vector<std::string> errors;
    for (std::string e : {WriteReport(dir / "report.json", record),
                          WritePly(dir / "cloud.ply", cloud_map),
                          mapping::WriteGeoJsonFile(dir / "map.geojson", map),
                          WriteMapPng(dir / "map.png", map, record.trajectory, boxes),
                          WriteTrajectoryCsv(dir / "trajectory.csv", record.trajectory),
                          planning::WriteBoxesJson(dir / "objects.json", boxes)}) {
        if (!e.empty()) errors.push_back(std::move(e));
    }
    return errors;
}

}  // namespace ariadne::mission
