#include <fstream>
#include <sstream>

#include "mapping/GeoJson.hpp"
#include "mapping/GeoJsonParse.hpp"

namespace ariadne::mapping {
namespace {

using nlohmann::json;
using namespace geojson;

std::string Sub(const std::string& pointer, std::size_t i) {
    return pointer + "/" + std::to_string(i);
}

geometry::LabeledRing Ring(const json& coordinates, const json& labels, const std::string& cp,
                           const std::string& lp, bool outer) {
    Array(coordinates, cp);
    Array(labels, lp);
    if (coordinates.size() < 4) Fail(cp, "a ring needs at least 4 positions (a closed triangle)");
    geometry::LabeledRing ring;
    for (std::size_t i = 0; i < coordinates.size(); ++i) {
        ring.vertices.push_back(Position(coordinates[i], Sub(cp, i)));
    }
    if (ring.vertices.front() != ring.vertices.back()) {
        Fail(cp, "ring is not closed (its last position differs from the first)");
    }
    ring.vertices.pop_back();
    if (labels.size() != ring.vertices.size()) {
        Fail(lp, "has " + std::to_string(labels.size()) + " labels for " +
                     std::to_string(ring.vertices.size()) + " edges");
    }
    for (std::size_t i = 0; i < labels.size(); ++i)
        ring.labels.push_back(Label(labels[i], Sub(lp, i)));
    const double area = geometry::SignedArea(ring.vertices);
    if (outer && !(area > 0.0)) Fail(cp, "an outer ring must be counter-clockwise (positive area)");
    if (!outer && !(area < 0.0)) Fail(cp, "a hole must be clockwise (negative area)");
    return ring;
}

/// Checks the feature's slice and height against the header; returns the slice's index.
std::size_t SliceOf(const json& props, const std::string& pp, const MapSnapshot& map) {
    const std::size_t slice = Index(Member(props, pp, "slice"), pp + "/slice");
    if (slice >= map.slices.size()) {
        Fail(pp + "/slice", "slice " + std::to_string(slice) + " is not among the " +
                                std::to_string(map.slices.size()) + " of /ariadne_map/slices");
    }
    if (Number(Member(props, pp, "height_m"), pp + "/height_m") !=
        map.slices[slice].spec.height_m) {
        Fail(pp + "/height_m",
             "differs from /ariadne_map/slices/" + std::to_string(slice) + "/height_m");
    }
    return slice;
}

void ReadPolygon(const json& feature, const std::string& fp, MapSnapshot& map) {
    const std::string pp = fp + "/properties", gp = fp + "/geometry";
    const json& props = Member(feature, fp, "properties");
    auto& polygons = map.slices[SliceOf(props, pp, map)].polygons;
    if (Index(Member(props, pp, "polygon"), pp + "/polygon") != polygons.size()) {
        Fail(pp + "/polygon", "expected polygon index " + std::to_string(polygons.size()) +
                                  " (the polygons of a slice are numbered in order from 0)");
    }
    const json& geometry = Member(feature, fp, "geometry");
    Expect(geometry, gp, "type", "Polygon");
    const json& rings = Array(Member(geometry, gp, "coordinates"), gp + "/coordinates");
    const json& labels = Array(Member(props, pp, "edge_labels"), pp + "/edge_labels");
    if (rings.empty()) Fail(gp + "/coordinates", "a polygon needs an outer ring");
    if (labels.size() != rings.size()) {
        Fail(pp + "/edge_labels", "has " + std::to_string(labels.size()) +
                                      " arrays of labels for " + std::to_string(rings.size()) +
                                      " rings");
    }
    geometry::LabeledPolygon polygon;
    for (std::size_t r = 0; r < rings.size(); ++r) {
        auto ring = Ring(rings[r], labels[r], Sub(gp + "/coordinates", r),
                         Sub(pp + "/edge_labels", r), r == 0);
        (r == 0 ? polygon.outer : polygon.holes.emplace_back()) = std::move(ring);
    }
    polygons.push_back(std::move(polygon));
}

void ReadViewpoint(const json& feature, const std::string& fp, MapSnapshot& map) {
    const std::string pp = fp + "/properties", gp = fp + "/geometry";
    const json& props = Member(feature, fp, "properties");
    if (Index(Member(props, pp, "index"), pp + "/index") != map.viewpoints.size()) {
        Fail(pp + "/index", "expected viewpoint index " + std::to_string(map.viewpoints.size()));
    }
    const json& geometry = Member(feature, fp, "geometry");
    Expect(geometry, gp, "type", "Point");
    SliceViewpoint v;
    v.position_m = Position(Member(geometry, gp, "coordinates"), gp + "/coordinates");
    v.heading_rad = Number(Member(props, pp, "heading_rad"), pp + "/heading_rad");
    v.fan_rad = Number(Member(props, pp, "fan_rad"), pp + "/fan_rad");
    if (!(v.fan_rad > 0.0)) Fail(pp + "/fan_rad", "must be positive");
    map.viewpoints.push_back(v);
}

/// An edge LineString must repeat edge `edge` of ring `ring` of its polygon, with its label.
void CheckEdge(const json& feature, const std::string& fp, const MapSnapshot& map,
               std::vector<std::vector<std::vector<std::vector<bool>>>>& found) {
    const std::string pp = fp + "/properties", gp = fp + "/geometry";
    const json& props = Member(feature, fp, "properties");
    const std::size_t s = SliceOf(props, pp, map);
    const std::size_t p = Index(Member(props, pp, "polygon"), pp + "/polygon");
    if (p >= map.slices[s].polygons.size()) Fail(pp + "/polygon", "no such polygon in its slice");
    const auto& polygon = map.slices[s].polygons[p];
    const std::size_t r = Index(Member(props, pp, "ring"), pp + "/ring");
    if (r > polygon.holes.size()) Fail(pp + "/ring", "no such ring in its polygon");
    const geometry::LabeledRing& ring = r == 0 ? polygon.outer : polygon.holes[r - 1];
    const std::size_t e = Index(Member(props, pp, "edge"), pp + "/edge");
    if (e >= ring.vertices.size()) Fail(pp + "/edge", "no such edge in its ring");
    if (found[s][p][r][e]) Fail(pp + "/edge", "this edge appears twice");
    found[s][p][r][e] = true;
    const json& geometry = Member(feature, fp, "geometry");
    Expect(geometry, gp, "type", "LineString");
    const json& coords = Array(Member(geometry, gp, "coordinates"), gp + "/coordinates");
    if (coords.size() != 2) Fail(gp + "/coordinates", "an edge has exactly two positions");
    const Eigen::Vector2d a = Position(coords[0], gp + "/coordinates/0");
    const Eigen::Vector2d b = Position(coords[1], gp + "/coordinates/1");
    if (a != ring.vertices[e] || b != ring.vertices[(e + 1) % ring.vertices.size()]) {
        Fail(gp + "/coordinates", "differs from the polygon's edge it names");
    }
    if (Label(Member(props, pp, "label"), pp + "/label") != ring.labels[e]) {
        Fail(pp + "/label", "differs from the polygon's edge_labels");
    }
}

void ReadEdges(const json& features, const std::vector<std::size_t>& edge_features,
               MapSnapshot& map) {
    std::vector<std::vector<std::vector<std::vector<bool>>>> found(map.slices.size());
    std::size_t expected = 0;
    for (std::size_t s = 0; s < map.slices.size(); ++s) {
        for (const auto& polygon : map.slices[s].polygons) {
            auto& rings = found[s].emplace_back();
            rings.emplace_back(polygon.outer.vertices.size(), false);
            for (const auto& hole : polygon.holes) rings.emplace_back(hole.vertices.size(), false);
            expected += polygon.outer.vertices.size();
            for (const auto& hole : polygon.holes) expected += hole.vertices.size();
        }
    }
    for (std::size_t i : edge_features) CheckEdge(features[i], Sub("/features", i), map, found);
    if (edge_features.size() != expected) {
        Fail("/features", "has " + std::to_string(edge_features.size()) + " edge features for " +
                              std::to_string(expected) + " polygon edges");
    }
}

MapSnapshot ReadDocument(const json& doc) {
    Expect(doc, "", "type", "FeatureCollection");
    const json& header = Member(doc, "", "ariadne_map");
    const int version =
        static_cast<int>(Index(Member(header, "/ariadne_map", "version"), "/ariadne_map/version"));
    if (version != kGeoJsonMapVersion) {
        Fail("/ariadne_map/version", "unsupported version " + std::to_string(version) +
                                         " (this reader knows " +
                                         std::to_string(kGeoJsonMapVersion) + ")");
    }
    Expect(header, "/ariadne_map", "frame", "map");
    Expect(header, "/ariadne_map", "units", "m");
    MapSnapshot map;
    const json& slices = Array(Member(header, "/ariadne_map", "slices"), "/ariadne_map/slices");
    for (std::size_t s = 0; s < slices.size(); ++s) {
        const std::string sp = Sub("/ariadne_map/slices", s);
        SliceMap& slice = map.slices.emplace_back();
        slice.spec.height_m = Number(Member(slices[s], sp, "height_m"), sp + "/height_m");
        slice.spec.half_thickness_m =
            Number(Member(slices[s], sp, "half_thickness_m"), sp + "/half_thickness_m");
        if (!(slice.spec.half_thickness_m > 0.0))
            Fail(sp + "/half_thickness_m", "must be positive");
    }
    const json& features = Array(Member(doc, "", "features"), "/features");
    std::vector<std::size_t> edge_features;
    for (std::size_t i = 0; i < features.size(); ++i) {
        const std::string fp = Sub("/features", i);
        Expect(features[i], fp, "type", "Feature");
        const std::string kind =
            String(Member(Member(features[i], fp, "properties"), fp + "/properties", "kind"),
                   fp + "/properties/kind");
        if (kind == "free_space")
            ReadPolygon(features[i], fp, map);
        else if (kind == "edge")
            edge_features.push_back(i);
        else if (kind == "viewpoint")
            ReadViewpoint(features[i], fp, map);
        else
            Fail(fp + "/properties/kind",
                 "unknown kind \"" + kind + "\" (free_space, edge, viewpoint)");
    }
    ReadEdges(features, edge_features, map);
    return map;
}

}  // namespace

GeoJsonReadResult ReadGeoJson(const std::string& text) {
    GeoJsonReadResult result;
    try {
        result.map = ReadDocument(json::parse(text));
        result.ok = true;
    } catch (const json::parse_error& e) {
        result.error = std::string("not JSON: ") + e.what();
    } catch (const GeoJsonError& e) {
        result.error = e.pointer + ": " + e.message;
    }
    return result;
}

GeoJsonReadResult ReadGeoJsonFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        GeoJsonReadResult result;
        result.error = path.string() + ": cannot open for reading";
        return result;
    }
    std::ostringstream text;
    text << in.rdbuf();
    GeoJsonReadResult result = ReadGeoJson(text.str());
    if (!result.ok) result.error = path.string() + ": " + result.error;
    return result;
}

}  // namespace ariadne::mapping
