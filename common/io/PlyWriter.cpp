#include "io/PlyWriter.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>

namespace ariadne::io {
namespace {

// Appends a float32 in little-endian byte order, whatever the host's order.
void AppendFloatLe(std::string& out, float value) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof(bits));
    for (int shift = 0; shift < 32; shift += 8) {
        out.push_back(static_cast<char>((bits >> shift) & 0xFFU));
    }
}

std::string Header(const geometry::PointCloud& cloud, const PlyWriteOptions& options,
                   bool with_reflectance) {
    std::string h = "ply\nformat binary_little_endian 1.0\n";
    for (const std::string& c : options.comments) h += "comment " + c + "\n";
    h += "element vertex " + std::to_string(cloud.size()) + "\n";
    h += "property float x\nproperty float y\nproperty float z\n";
    if (with_reflectance) h += "property float reflectance\n";
    return h + "end_header\n";
}

}  // namespace

WriteResult WritePly(const std::filesystem::path& path, const geometry::PointCloud& cloud,
                     const PlyWriteOptions& options) {
    for (const std::string& c : options.comments) {
        if (c.find_first_of("\r\n") != std::string::npos) {
            return {path.string() + ": a PLY comment may not contain a line break"};
        }
    }
    if (cloud.HasReflectance() && cloud.reflectance.size() != cloud.size()) {
        return {path.string() + ": the cloud has " + std::to_string(cloud.reflectance.size()) +
                " reflectances for " + std::to_string(cloud.size()) + " points"};
    }
    const bool with_reflectance = options.write_reflectance && cloud.HasReflectance();
    std::string bytes = Header(cloud, options, with_reflectance);
    bytes.reserve(bytes.size() + cloud.size() * (with_reflectance ? 16 : 12));
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        for (int k = 0; k < 3; ++k) AppendFloatLe(bytes, static_cast<float>(cloud.points[i][k]));
        if (with_reflectance) AppendFloatLe(bytes, cloud.reflectance[i]);
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return {path.string() + ": cannot open for writing"};
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) return {path.string() + ": write failed"};
    return {};
}

}  // namespace ariadne::io
