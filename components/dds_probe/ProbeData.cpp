#include "ProbeData.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

#include "conversions/MotionConversions.hpp"
#include "conversions/PoseConversions.hpp"

namespace ariadne::probe {
namespace {

// splitmix64: a cheap, well-mixed value per (index, cell).
std::uint64_t Mix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

double Unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

geometry::Scan3D ExpectedScan(const ProbeParams& params, std::uint64_t index) {
    geometry::ScannerGeometry g;
    g.points_per_slice = params.points_per_slice;
    g.slices = params.slices;
    geometry::Scan3D scan = geometry::MakeEmptyScan(g);
    scan.sequence = index;
    const std::uint64_t base = Mix(index * 0x100000001B3ull);
    for (std::size_t s = 0; s < scan.slice_pitch_rad.size(); ++s) {
        scan.slice_pitch_rad[s] += 1e-4 * (Unit(Mix(base ^ (s + 1))) - 0.5);
    }
    for (std::size_t i = 0; i < scan.CellCount(); ++i) {
        const std::uint64_t h = Mix(base + i);
        scan.valid[i] = (h & 15u) != 0 ? 1 : 0;
        scan.range_m[i] = scan.valid[i] ? static_cast<float>(0.1 + 31.8 * Unit(h)) : 0.0f;
        scan.reflectance[i] = static_cast<float>((h >> 8) & 1023u) / 1023.0f;
    }
    scan.T_odom_robot = {0.01 * static_cast<double>(index), -0.5,
                         0.001 * static_cast<double>(index)};
    return scan;
}

idl::Pose2D PoseFor(std::uint64_t index, double offset) {
    return conversions::ToIdl(geometry::Pose2{
        0.001 * static_cast<double>(index) + offset, std::sin(0.01 * static_cast<double>(index)),
        std::remainder(0.003 * static_cast<double>(index), 6.283)});
}

template <class T>
std::string Field(bool same, const char* field, std::uint64_t index) {
    if (same) return {};
    return std::string(T::kName) + " " + std::to_string(index) + ": " + field + " differs";
}

}  // namespace

double WallSeconds() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

// ---- scans ----

ScanKind::Sample ScanKind::Make(const ProbeParams& params, std::uint64_t index) {
    return conversions::ToIdl(
        conversions::ScanMessage{ExpectedScan(params, index), index + 1, "ariadne-dds-probe"});
}

void ScanKind::Stamp(Sample& sample, double wall_s) {
    sample.stamp_start().sec(wall_s);
    sample.stamp_end().sec(wall_s);
}

void ScanKind::Corrupt(Sample& sample, Corruption corruption) {
    if (corruption == Corruption::kGridSize) {
        sample.range_m().resize(sample.range_m().size() / 2);  // grid sizes disagree
        return;
    }
    for (std::size_t i = 0; i < sample.valid().size(); ++i) {
        if (sample.valid()[i]) {
            sample.range_m()[i] = std::nanf("");  // NaN where a valid cell needs a range
            return;
        }
    }
}

dds::Decoded<ScanKind::Value> ScanKind::Decode(const Sample& sample) {
    return conversions::FromIdl(sample);
}

std::string ScanKind::Compare(const ProbeParams& params, std::uint64_t index, const Value& v) {
    const geometry::Scan3D e = ExpectedScan(params, index);
    const geometry::Scan3D& a = v.scan;
    const auto same_floats = [](const std::vector<float>& x, const std::vector<float>& y) {
        return x.size() == y.size() &&
               std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0;
    };
    for (const std::string& error :
         {Field<ScanKind>(a.geometry.points_per_slice == e.geometry.points_per_slice &&
                              a.geometry.slices == e.geometry.slices,
                          "geometry", index),
          Field<ScanKind>(a.slice_pitch_rad == e.slice_pitch_rad, "slice_pitch_rad", index),
          Field<ScanKind>(same_floats(a.range_m, e.range_m), "range_m", index),
          Field<ScanKind>(same_floats(a.reflectance, e.reflectance), "reflectance", index),
          Field<ScanKind>(a.valid == e.valid, "valid", index),
          Field<ScanKind>(a.T_odom_robot.x_m == e.T_odom_robot.x_m &&
                              a.T_odom_robot.yaw_rad == e.T_odom_robot.yaw_rad,
                          "odom_pose", index),
          Field<ScanKind>(v.request_id == index + 1, "request_id", index),
          Field<ScanKind>(a.cell_points_robot.empty(), "cell points", index)}) {
        if (!error.empty()) return error;
    }
    return {};
}

// ---- odometry ----

OdometryKind::Sample OdometryKind::Make(const ProbeParams&, std::uint64_t index) {
    idl::Odometry o;
    o.sequence_number(index);
    o.odom_pose(PoseFor(index, 0.0));
    o.map_pose(PoseFor(index, 1.0));
    o.linear_mps(0.8 * Unit(Mix(index)));
    o.angular_radps(Unit(Mix(index + 7)) - 0.5);
    for (std::size_t i = 0; i < 9; ++i)
        o.pose_covariance()[i] = (i % 4 == 0) ? 1e-4 * static_cast<double>(1 + index % 5) : 0.0;
    return o;
}

void OdometryKind::Stamp(Sample& sample, double wall_s) { sample.stamp().sec(wall_s); }

void OdometryKind::Corrupt(Sample& sample, Corruption) { sample.odom_pose().x_m(std::nan("")); }

dds::Decoded<OdometryKind::Value> OdometryKind::Decode(const Sample& sample) {
    return conversions::Validated(sample);
}

std::string OdometryKind::Compare(const ProbeParams& params, std::uint64_t index, const Value& v) {
    Sample e = Make(params, index);
    e.stamp(v.stamp());
    return Field<OdometryKind>(e == v, "a field", index);
}

// ---- goals ----

GoalKind::Sample GoalKind::Make(const ProbeParams&, std::uint64_t index) {
    idl::MotionGoal g;
    g.goal_id(index + 1);
    g.target(PoseFor(index, 2.0));
    for (std::uint64_t w = 0; w < index % 4; ++w) g.waypoints().push_back(PoseFor(index + w, 1.0));
    g.max_speed_mps(0.1 + 0.7 * Unit(Mix(index + 3)));
    return g;
}

void GoalKind::Stamp(Sample& sample, double wall_s) { sample.stamp().sec(wall_s); }

void GoalKind::Corrupt(Sample& sample, Corruption) { sample.target().y_m(std::nan("")); }

dds::Decoded<GoalKind::Value> GoalKind::Decode(const Sample& sample) {
    return conversions::Validated(sample);
}

std::string GoalKind::Compare(const ProbeParams& params, std::uint64_t index, const Value& v) {
    Sample e = Make(params, index);
    e.stamp(v.stamp());
    return Field<GoalKind>(e == v, "a field", index);
}

}  // namespace ariadne::probe
