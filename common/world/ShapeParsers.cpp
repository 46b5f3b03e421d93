#include "world/ShapeParsers.hpp"

#include <cmath>
#include <sstream>

#include "geometry/Polygon2.hpp"

// GCC 12 at -O3 reports std::optional values read after has_value() checks as maybe
// uninitialized (a known false positive); every read below follows such a check.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace ariadne::world {
namespace {

std::string Num(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

// n positive numbers (sizes) under `key`.
std::optional<std::vector<double>> RequiredSizes(YamlReader& r, const YamlField& map,
                                                 std::string_view key, std::size_t n,
                                                 std::string_view expected) {
    const auto field = r.Required(map, key, expected);
    if (!field) return std::nullopt;
    const auto values = r.Numbers(*field, n, expected);
    if (!values) return std::nullopt;
    for (std::size_t i = 0; i < n; ++i) {
        if ((*values)[i] <= 0.0) {
            r.Error(r.Element(*field, i), "expected a positive size (m), got " + Num((*values)[i]) +
                                              ((*values)[i] == 0.0 ? " (zero)" : " (negative)"));
            return std::nullopt;
        }
    }
    return values;
}

// bottom and top of a vertical extent, top above bottom.
std::optional<std::pair<double, double>> BottomTop(YamlReader& r, const YamlField& map) {
    const auto bottom = RequiredNumber(r, map, "bottom", "a height in m");
    const auto top_field = r.Required(map, "top", "a height in m above bottom");
    const auto top = top_field ? r.Number(*top_field, "a height in m") : std::nullopt;
    if (!bottom || !top) return std::nullopt;
    if (*top <= *bottom) {
        r.Error(*top_field, "expected top above bottom (a positive height), got top " + Num(*top) +
                                " <= bottom " + Num(*bottom));
        return std::nullopt;
    }
    return std::make_pair(*bottom, *top);
}

std::optional<WallOpening> ParseOpening(YamlReader& r, const YamlField& f, const WallsSpec& walls) {
    if (!r.ExpectMap(f, "an opening {segment, offset, width, bottom, top}")) return std::nullopt;
    r.CheckKeys(f, {"segment", "offset", "width", "bottom", "top"});
    const std::size_t segments = walls.closed ? walls.points.size() : walls.points.size() - 1;
    const auto seg_field = r.Required(f, "segment", "a segment index");
    const auto seg = seg_field ? r.Integer(*seg_field, "a segment index (integer)") : std::nullopt;
    const auto offset_field = r.Required(f, "offset", "a distance in m from the segment's start");
    const auto offset = offset_field ? r.NonNegative(*offset_field, "m") : std::nullopt;
    const auto width = RequiredPositive(r, f, "width", "m");
    const auto bottom_field = r.Required(f, "bottom", "a height in m");
    const auto bottom = bottom_field ? r.NonNegative(*bottom_field, "m") : std::nullopt;
    const auto top_field = r.Required(f, "top", "a height in m");
    const auto top = top_field ? r.Positive(*top_field, "m") : std::nullopt;
    if (!seg || !offset || !width || !bottom || !top) return std::nullopt;
    if (*seg < 0 || *seg >= static_cast<long long>(segments)) {
        r.Error(*seg_field, "the opening lies outside the wall: segment " + std::to_string(*seg) +
                                " does not exist (expected 0.." + std::to_string(segments - 1) +
                                ")");
        return std::nullopt;
    }
    const auto i = static_cast<std::size_t>(*seg);
    const double length = (walls.points[(i + 1) % walls.points.size()] - walls.points[i]).norm();
    bool ok = true;
    if (*offset + *width > length + 1e-9) {
        r.Error(*offset_field, "the opening lies outside its segment: offset " + Num(*offset) +
                                   " + width " + Num(*width) + " m exceeds segment " +
                                   std::to_string(i) + "'s length " + Num(length) + " m");
        ok = false;
    }
    if (*top <= *bottom) {
        r.Error(*top_field,
                "expected top above bottom, got top " + Num(*top) + " <= bottom " + Num(*bottom));
        ok = false;
    } else if (*top > walls.height_m) {
        r.Error(*top_field, "the opening is taller than the wall: top " + Num(*top) +
                                " m > wall height " + Num(walls.height_m) + " m");
        ok = false;
    }
    if (!ok) return std::nullopt;
    return WallOpening{static_cast<int>(i), *offset, *width, *bottom, *top};
}

// Consecutive points must differ; with closed: true the last also differs from the first.
bool CheckSegments(YamlReader& r, const YamlField& points_field, const WallsSpec& spec) {
    const std::size_t n = spec.points.size();
    if (spec.closed && n < 3) {
        r.Error(points_field,
                "a closed walls polyline needs at least 3 points, got " + std::to_string(n));
        return false;
    }
    const std::size_t segments = spec.closed ? n : n - 1;
    for (std::size_t i = 0; i < segments; ++i) {
        const std::size_t j = (i + 1) % n;
        if ((spec.points[j] - spec.points[i]).norm() < 1e-9) {
            r.Error(r.Element(points_field, j), "point " + std::to_string(j) + " repeats point " +
                                                    std::to_string(i) + ": segment " +
                                                    std::to_string(i) + " has zero length");
            return false;
        }
    }
    return true;
}

}  // namespace

std::optional<ObjectInfo> ParseInfo(YamlReader& r, const YamlField& body) {
    ObjectInfo info;
    bool ok = true;
    if (const auto name = r.Optional(body, "name")) {
        const auto value = r.String(*name, "a name (string)");
        ok = value.has_value();
        if (value) info.name = *value;
    }
    if (const auto refl = r.Optional(body, "reflectance")) {
        info.reflectance = r.InRange(*refl, 0.0, 1.0, "reflectance");
        ok = ok && info.reflectance.has_value();
    }
    if (!ok) return std::nullopt;
    return info;
}

std::optional<double> RequiredNumber(YamlReader& r, const YamlField& map, std::string_view key,
                                     std::string_view expected) {
    const auto field = r.Required(map, key, expected);
    return field ? r.Number(*field, expected) : std::nullopt;
}

std::optional<double> RequiredPositive(YamlReader& r, const YamlField& map, std::string_view key,
                                       std::string_view unit) {
    const auto field = r.Required(map, key, "a positive number (" + std::string(unit) + ")");
    return field ? r.Positive(*field, unit) : std::nullopt;
}

std::optional<std::vector<double>> RequiredNumbers(YamlReader& r, const YamlField& map,
                                                   std::string_view key, std::size_t n,
                                                   std::string_view expected) {
    const auto field = r.Required(map, key, expected);
    return field ? r.Numbers(*field, n, expected) : std::nullopt;
}

bool ParseWalls(YamlReader& r, const YamlField& f, WorldBuilder& builder) {
    r.CheckKeys(f, {"points", "closed", "height", "thickness", "openings", "name", "reflectance"});
    const auto info = ParseInfo(r, f);
    const auto points_field =
        r.Required(f, "points", "a polyline [[x, y], ...] of at least 2 points");
    const auto points = points_field ? r.Points2(*points_field, 2) : std::nullopt;
    const auto closed_field = r.Optional(f, "closed");
    const auto closed = closed_field ? r.Bool(*closed_field) : std::optional<bool>(false);
    const auto height = RequiredPositive(r, f, "height", "m");
    const auto thickness = RequiredPositive(r, f, "thickness", "m");
    if (!info || !points || !closed || !height || !thickness) return false;
    WallsSpec spec;
    spec.points = *points;
    spec.closed = *closed;
    spec.height_m = *height;
    spec.thickness_m = *thickness;
    if (!CheckSegments(r, *points_field, spec)) return false;
    bool ok = true;
    if (const auto openings = r.Optional(f, "openings")) {
        if (!r.ExpectSequence(*openings, "a sequence of openings")) return false;
        for (std::size_t i = 0; i < openings->node.size(); ++i) {
            const auto opening = ParseOpening(r, r.Element(*openings, i), spec);
            ok = ok && opening.has_value();
            if (opening) spec.openings.push_back(*opening);
        }
    }
    if (!ok) return false;
    builder.AddWalls(spec, *info);
    return true;
}

bool ParseBox(YamlReader& r, const YamlField& f, WorldBuilder& builder) {
    r.CheckKeys(f, {"center", "size", "yaw", "name", "reflectance"});
    const auto info = ParseInfo(r, f);
    const auto center = RequiredNumbers(r, f, "center", 3, "the box's centre [x, y, z] in m");
    const auto size = RequiredSizes(r, f, "size", 3, "sizes [x, y, z] in m");
    const auto yaw_field = r.Optional(f, "yaw");
    const auto yaw =
        yaw_field ? r.Number(*yaw_field, "a yaw in degrees") : std::optional<double>(0.0);
    if (!info || !center || !size || !yaw) return false;
    builder.AddBox(
        {{(*center)[0], (*center)[1], (*center)[2]}, {(*size)[0], (*size)[1], (*size)[2]}, *yaw},
        *info);
    return true;
}

bool ParseCylinder(YamlReader& r, const YamlField& f, WorldBuilder& builder) {
    r.CheckKeys(f, {"center", "radius", "bottom", "top", "name", "reflectance"});
    const auto info = ParseInfo(r, f);
    const auto center = RequiredNumbers(r, f, "center", 2, "the axis position [x, y] in m");
    const auto radius = RequiredPositive(r, f, "radius", "m");
    const auto extent = BottomTop(r, f);
    if (!info || !center || !radius || !extent) return false;
    builder.AddCylinder({{(*center)[0], (*center)[1]}, *radius, extent->first, extent->second},
                        *info);
    return true;
}

bool ParsePrism(YamlReader& r, const YamlField& f, WorldBuilder& builder) {
    r.CheckKeys(f, {"polygon", "bottom", "top", "name", "reflectance"});
    const auto info = ParseInfo(r, f);
    const auto polygon_field = r.Required(f, "polygon", "a simple polygon [[x, y], ...]");
    const auto polygon = polygon_field ? r.Points2(*polygon_field, 3) : std::nullopt;
    const auto extent = BottomTop(r, f);
    if (!info || !polygon || !extent) return false;
    if (!geometry::IsSimple(*polygon)) {
        r.Error(*polygon_field, "the prism polygon intersects itself (expected a simple polygon)");
        return false;
    }
    if (std::abs(geometry::SignedArea(*polygon)) < 1e-12) {
        r.Error(*polygon_field, "the prism polygon has no area (its points are collinear)");
        return false;
    }
    builder.AddPrism({*polygon, extent->first, extent->second}, *info);
    return true;
}

bool ParseTable(YamlReader& r, const YamlField& f, WorldBuilder& builder) {
    r.CheckKeys(f, {"center", "size", "height", "top_thickness", "leg_radius", "leg_inset", "yaw",
                    "name", "reflectance"});
    const auto info = ParseInfo(r, f);
    const auto center = RequiredNumbers(r, f, "center", 2, "the table's centre [x, y] in m");
    const auto size = RequiredSizes(r, f, "size", 2, "the top's sizes [x, y] in m");
    const auto height = RequiredPositive(r, f, "height", "m");
    const auto thickness_field = r.Required(f, "top_thickness", "a positive number (m)");
    const auto thickness = thickness_field ? r.Positive(*thickness_field, "m") : std::nullopt;
    const auto radius = RequiredPositive(r, f, "leg_radius", "m");
    const auto inset_field = r.Required(f, "leg_inset", "a distance in m inside the top's edges");
    const auto inset = inset_field ? r.NonNegative(*inset_field, "m") : std::nullopt;
    const auto yaw = RequiredNumber(r, f, "yaw", "a yaw in degrees");
    if (!info || !center || !size || !height || !thickness || !radius || !inset || !yaw)
        return false;
    if (*thickness >= *height) {
        r.Error(*thickness_field, "the top (" + Num(*thickness) +
                                      " m thick) must be thinner than the "
                                      "table is high (" +
                                      Num(*height) + " m)");
        return false;
    }
    const double min_size = std::min((*size)[0], (*size)[1]);
    if (*inset < *radius || *inset > min_size - *radius) {
        r.Error(*inset_field,
                "the legs would stand outside the top: expected leg_radius " + Num(*radius) +
                    " <= leg_inset <= smaller top size - leg_radius = " + Num(min_size - *radius) +
                    " m, got " + Num(*inset));
        return false;
    }
    builder.AddTable({{(*center)[0], (*center)[1]},
                      {(*size)[0], (*size)[1]},
                      *height,
                      *thickness,
                      *radius,
                      *inset,
                      *yaw},
                     *info);
    return true;
}

}  // namespace ariadne::world
