#include "conversions/ScanConversions.hpp"

#include <vector>

#include "conversions/Errors.hpp"
#include "conversions/PoseConversions.hpp"

namespace ariadne::conversions {
namespace {

// Size checks on the wire type, before anything is allocated from its numbers.
std::vector<std::string> CheckWireSizes(const idl::Scan3D& s) {
    std::vector<std::string> errors;
    const auto& g = s.geometry();
    const std::int64_t cells =
        static_cast<std::int64_t>(g.points_per_slice()) * static_cast<std::int64_t>(g.slices());
    if (g.points_per_slice() < 2 || g.slices() < 2 || cells > kMaxScanCells) {
        errors.push_back("geometry " + std::to_string(g.slices()) + " x " +
                         std::to_string(g.points_per_slice()) + " is not a plausible grid (2.." +
                         std::to_string(kMaxScanCells) + " cells)");
        return errors;
    }
    const std::size_t n = static_cast<std::size_t>(cells);
    const bool any_xyz = !s.cell_x_m().empty() || !s.cell_y_m().empty() || !s.cell_z_m().empty();
    if (any_xyz &&
        (s.cell_x_m().size() != n || s.cell_y_m().size() != n || s.cell_z_m().size() != n)) {
        errors.push_back("cell_x/y/z_m have " + std::to_string(s.cell_x_m().size()) + "/" +
                         std::to_string(s.cell_y_m().size()) + "/" +
                         std::to_string(s.cell_z_m().size()) + " values: all empty or " +
                         std::to_string(n) + " each");
    }
    for (std::uint8_t v : s.valid()) {
        if (v > 1) {
            errors.push_back("valid holds " + std::to_string(v) + " (only 0 or 1 allowed)");
            break;
        }
    }
    for (const auto& [stamp, field] :
         {std::pair{&s.stamp_start(), "stamp_start"}, std::pair{&s.stamp_end(), "stamp_end"}}) {
        if (auto e = CheckStamp(*stamp, field); !e.empty()) errors.push_back(e);
    }
    if (errors.empty() && s.stamp_end().sec() < s.stamp_start().sec()) {
        errors.push_back("stamp_end precedes stamp_start");
    }
    return errors;
}

}  // namespace

idl::ScannerGeometry ToIdl(const geometry::ScannerGeometry& g) {
    idl::ScannerGeometry out;
    out.points_per_slice(g.points_per_slice);
    out.slices(g.slices);
    out.fan_deg(g.fan_deg);
    out.pitch_min_deg(g.pitch_min_deg);
    out.pitch_max_deg(g.pitch_max_deg);
    out.mount_x_m(g.mount_x_m);
    out.mount_y_m(g.mount_y_m);
    out.mount_z_m(g.mount_z_m);
    out.optical_offset_z_m(g.optical_offset_z_m);
    out.min_range_m(g.min_range_m);
    out.max_range_m(g.max_range_m);
    return out;
}

geometry::ScannerGeometry FromIdl(const idl::ScannerGeometry& g) {
    geometry::ScannerGeometry out;
    out.points_per_slice = g.points_per_slice();
    out.slices = g.slices();
    out.fan_deg = g.fan_deg();
    out.pitch_min_deg = g.pitch_min_deg();
    out.pitch_max_deg = g.pitch_max_deg();
    out.mount_x_m = g.mount_x_m();
    out.mount_y_m = g.mount_y_m();
    out.mount_z_m = g.mount_z_m();
    out.optical_offset_z_m = g.optical_offset_z_m();
    out.min_range_m = g.min_range_m();
    out.max_range_m = g.max_range_m();
    return out;
}

idl::Scan3D ToIdl(const ScanMessage& message) {
    const geometry::Scan3D& scan = message.scan;
    idl::Scan3D out;
    out.sequence_number(scan.sequence);
    out.stamp_start(ToIdlTime(scan.stamp_start_s));
    out.stamp_end(ToIdlTime(scan.stamp_end_s));
    out.request_id(message.request_id);
    out.sensor_id(message.sensor_id);
    out.geometry(ToIdl(scan.geometry));
    out.slice_pitch_rad(scan.slice_pitch_rad);
    out.range_m(scan.range_m);
    out.reflectance(scan.reflectance);
    out.valid(scan.valid);
    if (!scan.cell_points_robot.empty()) {
        const std::size_t n = scan.cell_points_robot.size();
        out.cell_x_m().resize(n);
        out.cell_y_m().resize(n);
        out.cell_z_m().resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            out.cell_x_m()[i] = scan.cell_points_robot[i].x();
            out.cell_y_m()[i] = scan.cell_points_robot[i].y();
            out.cell_z_m()[i] = scan.cell_points_robot[i].z();
        }
    }
    out.odom_pose(ToIdl(scan.T_odom_robot));
    return out;
}

dds::Decoded<ScanMessage> FromIdl(const idl::Scan3D& s) {
    const std::string prefix = "Scan3D " + std::to_string(s.sequence_number()) + ": ";
    if (auto errors = CheckWireSizes(s); !errors.empty()) {
        return dds::Decoded<ScanMessage>::Error(prefix + JoinErrors(errors));
    }
    ScanMessage m;
    m.request_id = s.request_id();
    m.sensor_id = s.sensor_id();
    geometry::Scan3D& scan = m.scan;
    scan.sequence = s.sequence_number();
    scan.stamp_start_s = FromIdlTime(s.stamp_start());
    scan.stamp_end_s = FromIdlTime(s.stamp_end());
    scan.geometry = FromIdl(s.geometry());
    scan.slice_pitch_rad = s.slice_pitch_rad();
    scan.range_m = s.range_m();
    scan.reflectance = s.reflectance();
    scan.valid = s.valid();
    if (!s.cell_x_m().empty()) {
        scan.cell_points_robot.resize(s.cell_x_m().size());
        for (std::size_t i = 0; i < scan.cell_points_robot.size(); ++i) {
            scan.cell_points_robot[i] = {s.cell_x_m()[i], s.cell_y_m()[i], s.cell_z_m()[i]};
        }
    }
    scan.T_odom_robot = FromIdl(s.odom_pose());
    if (auto errors = geometry::Validate(scan); !errors.empty()) {
        return dds::Decoded<ScanMessage>::Error(prefix + JoinErrors(errors));
    }
    return dds::Decoded<ScanMessage>::Ok(std::move(m));
}

dds::Decoded<idl::ScanRequest> Validated(const idl::ScanRequest& r) {
    std::vector<std::string> errors;
    if (r.request_id() == 0) errors.push_back("request_id must not be 0");
    const int p = r.points_per_slice();
    if (p != 181 && p != 361 && p != 721) {
        errors.push_back("points_per_slice " + std::to_string(p) + " is not 181, 361 or 721");
    }
    if (r.slices() != 128 && r.slices() != 256) {
        errors.push_back("slices " + std::to_string(r.slices()) + " is not 128 or 256");
    }
    if (auto e = CheckStamp(r.stamp(), "stamp"); !e.empty()) errors.push_back(e);
    if (!errors.empty()) {
        return dds::Decoded<idl::ScanRequest>::Error(
            "ScanRequest " + std::to_string(r.request_id()) + ": " + JoinErrors(errors));
    }
    return dds::Decoded<idl::ScanRequest>::Ok(r);
}

}  // namespace ariadne::conversions
