#include "io/UosWriter.hpp"

#include <cstdio>
#include <fstream>
#include <system_error>

#include "io/UosFrame.hpp"

namespace ariadne::io {
namespace {

std::string FileError(const std::filesystem::path& file, const std::string& what) {
    return file.string() + ": " + what;
}

// Appends "x y z[ r]\n" with `decimals` digits after the point.
void AppendLine(std::string& out, const Eigen::Vector3d& p_uos_cm, const float* reflectance,
                int decimals) {
    char buffer[160];
    int n = std::snprintf(buffer, sizeof(buffer), "%.*f %.*f %.*f", decimals, p_uos_cm.x(),
                          decimals, p_uos_cm.y(), decimals, p_uos_cm.z());
    if (reflectance != nullptr && n > 0 && n < static_cast<int>(sizeof(buffer))) {
        n += std::snprintf(buffer + n, sizeof(buffer) - static_cast<std::size_t>(n), " %.6g",
                           static_cast<double>(*reflectance));
    }
    out.append(buffer, static_cast<std::size_t>(n));
    out.push_back('\n');
}

WriteResult WriteText(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) return {FileError(file, "cannot open for writing")};
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) return {FileError(file, "write failed")};
    return {};
}

std::filesystem::path Numbered(const std::filesystem::path& dir, int index, const char* suffix) {
    char name[32];
    std::snprintf(name, sizeof(name), "scan%03d%s", index, suffix);
    return dir / name;
}

}  // namespace

std::vector<std::string> Validate(const UosWriteOptions& options) {
    std::vector<std::string> errors;
    if (options.decimals < 0 || options.decimals > 8) errors.emplace_back("decimals must be 0..8");
    return errors;
}

std::filesystem::path UosScanPath(const std::filesystem::path& dir, int index) {
    return Numbered(dir, index, ".3d");
}
std::filesystem::path UosPosePath(const std::filesystem::path& dir, int index) {
    return Numbered(dir, index, ".pose");
}
std::filesystem::path UosFramesPath(const std::filesystem::path& dir, int index) {
    return Numbered(dir, index, ".frames");
}

WriteResult WriteUos3d(const std::filesystem::path& file, const geometry::Scan3D& scan,
                       const UosWriteOptions& options) {
    if (!Validate(options).empty()) return {FileError(file, Validate(options).front())};
    if (const auto errors = geometry::Validate(scan); !errors.empty()) {
        return {FileError(file, "not a consistent scan: " + errors.front())};
    }
    const int width = scan.geometry.points_per_slice;
    const int height = scan.geometry.slices;
    std::string text = std::to_string(width) + " x " + std::to_string(height) + "\n";
    text.reserve(scan.CellCount() * 48);
    const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    const float zero = 0.0F;
    for (int s = 0; s < height; ++s) {
        for (int p = 0; p < width; ++p) {
            const std::size_t i = scan.Index(s, p);
            const bool valid = scan.valid[i] != 0;
            const Eigen::Vector3d p_uos =
                valid ? OursPointToUos(geometry::CellPointInRobot(scan, s, p)) : origin;
            const float* r = options.reflectance ? (valid ? &scan.reflectance[i] : &zero) : nullptr;
            AppendLine(text, p_uos, r, options.decimals);
        }
    }
    return WriteText(file, text);
}

WriteResult WriteUos3d(const std::filesystem::path& file, const geometry::PointCloud& cloud_scan,
                       const UosWriteOptions& options) {
    if (!Validate(options).empty()) return {FileError(file, Validate(options).front())};
    if (cloud_scan.HasReflectance() && cloud_scan.reflectance.size() != cloud_scan.size()) {
        return {FileError(file, "the cloud has " + std::to_string(cloud_scan.reflectance.size()) +
                                    " reflectances for " + std::to_string(cloud_scan.size()) +
                                    " points")};
    }
    const bool with_reflectance = options.reflectance && cloud_scan.HasReflectance();
    std::string text;
    text.reserve(cloud_scan.size() * 48);
    for (std::size_t i = 0; i < cloud_scan.size(); ++i) {
        AppendLine(text, OursPointToUos(cloud_scan.points[i]),
                   with_reflectance ? &cloud_scan.reflectance[i] : nullptr, options.decimals);
    }
    return WriteText(file, text);
}

WriteResult WriteUosPose(const std::filesystem::path& file, const Eigen::Isometry3d& T_world_scan) {
    if (!T_world_scan.matrix().allFinite()) return {FileError(file, "the pose is not finite")};
    const Eigen::Matrix3d R = T_world_scan.linear();
    if (!(R.transpose() * R).isIdentity(1e-6) || R.determinant() < 0.0) {
        return {
            FileError(file, "the pose is not rigid (a .pose holds a rotation and a translation)")};
    }
    const UosEuler pose = OursToUosPoseDeg(T_world_scan);
    char text[256];
    std::snprintf(text, sizeof(text), "%.10g %.10g %.10g\n%.12g %.12g %.12g\n", pose.t_cm.x(),
                  pose.t_cm.y(), pose.t_cm.z(), pose.theta_rad.x(), pose.theta_rad.y(),
                  pose.theta_rad.z());
    return WriteText(file, text);
}

WriteResult WriteUosFrames(const std::filesystem::path& file,
                           const std::vector<Eigen::Isometry3d>& T_world_scan,
                           const std::vector<int>& tags) {
    if (!tags.empty() && tags.size() != T_world_scan.size()) {
        return {FileError(file, std::to_string(tags.size()) + " tags for " +
                                    std::to_string(T_world_scan.size()) + " poses")};
    }
    std::string text;
    for (std::size_t k = 0; k < T_world_scan.size(); ++k) {
        if (!T_world_scan[k].matrix().allFinite()) {
            return {FileError(file, "pose " + std::to_string(k) + " is not finite")};
        }
        for (double v : ToColumnMajor(OursTransformToUos(T_world_scan[k]))) {
            char number[40];
            std::snprintf(number, sizeof(number), "%.17g ", v);  // exact: rotations stay rigid
            text += number;
        }
        text += std::to_string(tags.empty() ? 0 : tags[k]) + "\n";
    }
    return WriteText(file, text);
}

WriteResult WriteUosScan(const std::filesystem::path& dir, int index, const geometry::Scan3D& scan,
                         const Eigen::Isometry3d& T_world_robot, const UosWriteOptions& options) {
    if (index < 0) return {FileError(dir, "scan index must be >= 0")};
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return {FileError(dir, "cannot create the folder: " + ec.message())};
    if (WriteResult r = WriteUos3d(UosScanPath(dir, index), scan, options); !r.ok()) return r;
    return WriteUosPose(UosPosePath(dir, index), T_world_robot);
}

}  // namespace ariadne::io
