#include <fstream>
#include <nlohmann/json.hpp>

#include "mapping/GeoJson.hpp"

namespace ariadne::mapping {
namespace {

using json = nlohmann::ordered_json;

const char* LabelName(geometry::EdgeLabel label) {
    return label == geometry::EdgeLabel::kSeen ? "seen" : "unseen";
}

json Position(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }

/// A closed GeoJSON ring: the first position repeated at the end.
json RingCoordinates(const geometry::LabeledRing& ring) {
    json out = json::array();
    for (const Eigen::Vector2d& v : ring.vertices) out.push_back(Position(v));
    if (!ring.vertices.empty()) out.push_back(Position(ring.vertices.front()));
    return out;
}

json RingLabels(const geometry::LabeledRing& ring) {
    json out = json::array();
    for (std::size_t i = 0; i < ring.vertices.size(); ++i) {
        out.push_back(
            LabelName(i < ring.labels.size() ? ring.labels[i] : geometry::EdgeLabel::kSeen));
    }
    return out;
}

json PolygonFeature(const geometry::LabeledPolygon& polygon, std::size_t slice, double height,
                    std::size_t index) {
    json coordinates = json::array({RingCoordinates(polygon.outer)});
    json labels = json::array({RingLabels(polygon.outer)});
    for (const auto& hole : polygon.holes) {
        coordinates.push_back(RingCoordinates(hole));
        labels.push_back(RingLabels(hole));
    }
    return {{"type", "Feature"},
            {"geometry", {{"type", "Polygon"}, {"coordinates", std::move(coordinates)}}},
            {"properties",
             {{"kind", "free_space"},
              {"slice", slice},
              {"height_m", height},
              {"polygon", index},
              {"area_m2", geometry::Area(polygon)},
              {"edge_labels", std::move(labels)}}}};
}

void AppendEdgeFeatures(const geometry::LabeledRing& ring, std::size_t slice, double height,
                        std::size_t polygon, std::size_t ring_index, json& features) {
    const std::size_t n = ring.vertices.size();
    for (std::size_t e = 0; e < n; ++e) {
        const geometry::EdgeLabel label =
            e < ring.labels.size() ? ring.labels[e] : geometry::EdgeLabel::kSeen;
        features.push_back(
            {{"type", "Feature"},
             {"geometry",
              {{"type", "LineString"},
               {"coordinates",
                json::array({Position(ring.vertices[e]), Position(ring.vertices[(e + 1) % n])})}}},
             {"properties",
              {{"kind", "edge"},
               {"slice", slice},
               {"height_m", height},
               {"polygon", polygon},
               {"ring", ring_index},
               {"edge", e},
               {"label", LabelName(label)}}}});
    }
}

json ViewpointFeature(const SliceViewpoint& v, std::size_t index) {
    return {{"type", "Feature"},
            {"geometry", {{"type", "Point"}, {"coordinates", Position(v.position_m)}}},
            {"properties",
             {{"kind", "viewpoint"},
              {"index", index},
              {"heading_rad", v.heading_rad},
              {"fan_rad", v.fan_rad}}}};
}

}  // namespace

std::string WriteGeoJson(const MapSnapshot& map, int indent) {
    json slices = json::array();
    json features = json::array();
    for (std::size_t s = 0; s < map.slices.size(); ++s) {
        const SliceMap& slice = map.slices[s];
        slices.push_back(
            {{"height_m", slice.spec.height_m}, {"half_thickness_m", slice.spec.half_thickness_m}});
        for (std::size_t p = 0; p < slice.polygons.size(); ++p) {
            features.push_back(PolygonFeature(slice.polygons[p], s, slice.spec.height_m, p));
        }
    }
    for (std::size_t s = 0; s < map.slices.size(); ++s) {
        const SliceMap& slice = map.slices[s];
        for (std::size_t p = 0; p < slice.polygons.size(); ++p) {
            const auto& polygon = slice.polygons[p];
            AppendEdgeFeatures(polygon.outer, s, slice.spec.height_m, p, 0, features);
            for (std::size_t h = 0; h < polygon.holes.size(); ++h) {
                AppendEdgeFeatures(polygon.holes[h], s, slice.spec.height_m, p, h + 1, features);
            }
        }
    }
    for (std::size_t v = 0; v < map.viewpoints.size(); ++v) {
        features.push_back(ViewpointFeature(map.viewpoints[v], v));
    }
    const json doc = {{"type", "FeatureCollection"},
                      {"ariadne_map",
                       {{"version", kGeoJsonMapVersion},
                        {"frame", "map"},
                        {"units", "m"},
                        {"slices", std::move(slices)}}},
                      {"features", std::move(features)}};
    return doc.dump(indent) + "\n";
}

std::string WriteGeoJsonFile(const std::filesystem::path& path, const MapSnapshot& map,
                             int indent) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return path.string() + ": cannot open for writing";
    out << WriteGeoJson(map, indent);
    out.close();
    if (!out) return path.string() + ": write failed";
    return {};
}

}  // namespace ariadne::mapping
