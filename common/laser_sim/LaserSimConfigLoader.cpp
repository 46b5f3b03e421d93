#include "laser_sim/LaserSimConfigLoader.hpp"

#include <fstream>
#include <limits>
#include <sstream>

// GCC 12 at -O3 reports std::optional values read after has_value() checks as maybe
// uninitialized (a known false positive); every read below follows such a check.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace ariadne::laser_sim {
namespace {

using world::YamlField;
using world::YamlReader;

// Overwrites `value` with the key's number when present and valid.
void ReadNumber(YamlReader& r, const YamlField& map, std::string_view key, double& value, double lo,
                double hi, std::string_view unit) {
    if (const auto f = r.Optional(map, key)) {
        if (const auto v = r.InRange(*f, lo, hi, unit)) value = *v;
    }
}

void ReadInt(YamlReader& r, const YamlField& map, std::string_view key, int& value, long long lo,
             long long hi) {
    const auto f = r.Optional(map, key);
    if (!f) return;
    const std::string expected =
        "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    const auto v = r.Integer(*f, expected);
    if (!v) return;
    if (*v < lo || *v > hi) {
        r.Error(*f, "expected " + expected + ", got " + std::to_string(*v));
        return;
    }
    value = static_cast<int>(*v);
}

void ReadGeometry(YamlReader& r, const YamlField& f, geometry::ScannerGeometry& g) {
    if (!r.ExpectMap(f, "a map of the scanner geometry's keys")) return;
    r.CheckKeys(
        f, {"points_per_slice", "slices", "fan_deg", "pitch_min_deg", "pitch_max_deg", "mount_x_m",
            "mount_y_m", "mount_z_m", "optical_offset_z_m", "min_range_m", "max_range_m"});
    constexpr double kBig = 1e6;
    ReadInt(r, f, "points_per_slice", g.points_per_slice, 2, 100000);
    ReadInt(r, f, "slices", g.slices, 2, 100000);
    ReadNumber(r, f, "fan_deg", g.fan_deg, 1e-6, 360.0, "deg");
    ReadNumber(r, f, "pitch_min_deg", g.pitch_min_deg, -90.0, 90.0, "deg");
    ReadNumber(r, f, "pitch_max_deg", g.pitch_max_deg, -90.0, 90.0, "deg");
    ReadNumber(r, f, "mount_x_m", g.mount_x_m, -kBig, kBig, "m");
    ReadNumber(r, f, "mount_y_m", g.mount_y_m, -kBig, kBig, "m");
    ReadNumber(r, f, "mount_z_m", g.mount_z_m, -kBig, kBig, "m");
    ReadNumber(r, f, "optical_offset_z_m", g.optical_offset_z_m, -kBig, kBig, "m");
    ReadNumber(r, f, "min_range_m", g.min_range_m, 0.0, kBig, "m");
    ReadNumber(r, f, "max_range_m", g.max_range_m, 1e-6, kBig, "m");
}

void ReadConfig(YamlReader& r, const YamlField& root, LaserSimConfig& c) {
    r.CheckKeys(root, {"geometry", "range_noise_sigma_m", "reflectance_noise_sigma",
                       "reflectance_half_range_m", "slice_time_1deg_s", "scan_overhead_s", "seed",
                       "threads"});
    if (const auto g = r.Optional(root, "geometry")) ReadGeometry(r, *g, c.geometry);
    constexpr double kBig = 1e6;
    ReadNumber(r, root, "range_noise_sigma_m", c.range_noise_sigma_m, 0.0, kBig, "m");
    ReadNumber(r, root, "reflectance_noise_sigma", c.reflectance_noise_sigma, 0.0, kBig, "");
    ReadNumber(r, root, "reflectance_half_range_m", c.reflectance_half_range_m, 1e-6, kBig, "m");
    ReadNumber(r, root, "slice_time_1deg_s", c.slice_time_1deg_s, 1e-9, kBig, "s");
    ReadNumber(r, root, "scan_overhead_s", c.scan_overhead_s, 0.0, kBig, "s");
    ReadInt(r, root, "threads", c.threads, 0, 4096);
    if (const auto f = r.Optional(root, "seed")) {
        const auto v = r.Integer(*f, "a non-negative integer seed");
        if (v && *v < 0)
            r.Error(*f, "expected a non-negative integer seed, got " + std::to_string(*v));
        if (v && *v >= 0) c.seed = static_cast<std::uint64_t>(*v);
    }
}

}  // namespace

std::string LaserSimConfigLoadResult::ErrorText() const {
    std::string text;
    for (const auto& e : errors) text += e.ToString() + "\n";
    return text;
}

LaserSimConfigLoadResult LoadLaserSimConfigText(const std::string& yaml,
                                                const std::string& display_name) {
    LaserSimConfigLoadResult result;
    YamlReader r(display_name, &result.errors);
    try {
        const auto root = r.Parse(yaml);
        if (!root || !r.ExpectMap(*root, "a map of scanner settings")) return result;
        ReadConfig(r, *root, result.config);
        if (!result.errors.empty()) return result;
        for (const auto& problem : Validate(result.config)) {
            result.errors.push_back({display_name, 0, 0, "", problem});
        }
    } catch (const std::exception& e) {
        result.errors.push_back({display_name, 0, 0, "", std::string("cannot read: ") + e.what()});
    }
    return result;
}

LaserSimConfigLoadResult LoadLaserSimConfigFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        LaserSimConfigLoadResult result;
        result.errors.push_back(
            {file.string(), 0, 0, "", "cannot open the scanner file (missing or unreadable)"});
        return result;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return LoadLaserSimConfigText(text.str(), file.string());
}

}  // namespace ariadne::laser_sim
