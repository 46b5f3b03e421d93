#include "PoseArgument.hpp"

#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

#include "geometry/Angles.hpp"

namespace ariadne::cli {

namespace {

bool ParseNumber(std::string_view text, double& value) {
    if (text.empty()) return false;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    return r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(value);
}

}  // namespace

std::optional<geometry::Pose2> ParsePoseArgument(const std::string& text) {
    std::vector<double> values;
    std::string_view rest(text);
    while (true) {
        const std::size_t comma = rest.find(',');
        double value = 0.0;
        if (!ParseNumber(rest.substr(0, comma), value)) return std::nullopt;
        values.push_back(value);
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    if (values.size() != 3) return std::nullopt;
    return geometry::Pose2{values[0], values[1], geometry::WrapToPi(geometry::DegToRad(values[2]))};
}

}  // namespace ariadne::cli
