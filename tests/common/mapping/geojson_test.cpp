#include "mapping/GeoJson.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "support/TestPaths.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Vector2d;
using geometry::EdgeLabel;
using nlohmann::json;

/// A map with awkward doubles, two slices (one empty), a polygon with a hole, and viewpoints.
MapSnapshot SampleMap() {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
    MapSnapshot map;
    SliceMap low;
    low.spec = {0.5, 0.05};
    geometry::LabeledPolygon room;
    room.outer.vertices = {
        {0.1 + jitter(rng), -0.2}, {4.0 / 3.0, 1e-17}, {3.0, 2.0 + jitter(rng)}, {-1e6 / 7.0, 3.3}};
    room.outer.labels = {EdgeLabel::kSeen, EdgeLabel::kUnseen, EdgeLabel::kSeen,
                         EdgeLabel::kUnseen};
    room.holes.push_back(
        {{{1, 1}, {1, 1.5}, {1.5 + jitter(rng), 1.5}, {1.5, 1}},
         {EdgeLabel::kSeen, EdgeLabel::kSeen, EdgeLabel::kUnseen, EdgeLabel::kSeen}});
    low.polygons.push_back(room);
    geometry::LabeledPolygon island;
    island.outer.vertices = {{10, 10}, {11, 10}, {10.5, 11}};
    island.outer.labels.assign(3, EdgeLabel::kUnseen);
    low.polygons.push_back(island);
    map.slices.push_back(low);
    map.slices.push_back(SliceMap{SliceSpec{1.2, 0.025}, {}});
    map.viewpoints.push_back({{0.3, 0.1}, 0.7853981633974483, std::acos(-1.0)});
    map.viewpoints.push_back({{2.0 / 3.0, -1.0 / 3.0}, -2.0, 2.0 * std::acos(-1.0)});
    return map;
}

void ExpectSameMap(const MapSnapshot& a, const MapSnapshot& b) {
    ASSERT_EQ(a.slices.size(), b.slices.size());
    for (std::size_t s = 0; s < a.slices.size(); ++s) {
        EXPECT_EQ(a.slices[s].spec.height_m, b.slices[s].spec.height_m);
        EXPECT_EQ(a.slices[s].spec.half_thickness_m, b.slices[s].spec.half_thickness_m);
        ASSERT_EQ(a.slices[s].polygons.size(), b.slices[s].polygons.size());
        for (std::size_t p = 0; p < a.slices[s].polygons.size(); ++p) {
            const auto& x = a.slices[s].polygons[p];
            const auto& y = b.slices[s].polygons[p];
            EXPECT_EQ(x.outer.vertices, y.outer.vertices);  // bit for bit
            EXPECT_EQ(x.outer.labels, y.outer.labels);
            ASSERT_EQ(x.holes.size(), y.holes.size());
            for (std::size_t h = 0; h < x.holes.size(); ++h) {
                EXPECT_EQ(x.holes[h].vertices, y.holes[h].vertices);
                EXPECT_EQ(x.holes[h].labels, y.holes[h].labels);
            }
        }
    }
    ASSERT_EQ(a.viewpoints.size(), b.viewpoints.size());
    for (std::size_t v = 0; v < a.viewpoints.size(); ++v) {
        EXPECT_EQ(a.viewpoints[v].position_m, b.viewpoints[v].position_m);
        EXPECT_EQ(a.viewpoints[v].heading_rad, b.viewpoints[v].heading_rad);
        EXPECT_EQ(a.viewpoints[v].fan_rad, b.viewpoints[v].fan_rad);
    }
}

TEST(GeoJson, RoundTripIsExact) {
    const MapSnapshot map = SampleMap();
    for (int indent : {-1, 2}) {
        const GeoJsonReadResult back = ReadGeoJson(WriteGeoJson(map, indent));
        ASSERT_TRUE(back.ok) << back.error;
        ExpectSameMap(map, back.map);
    }
}

TEST(GeoJson, EveryEdgeIsALineStringWithItsLabel) {
    const json doc = json::parse(WriteGeoJson(SampleMap()));
    int edges = 0, seen = 0, polygons = 0;
    for (const auto& f : doc["features"]) {
        const std::string kind = f["properties"]["kind"];
        if (kind == "edge") {
            EXPECT_EQ(f["geometry"]["type"], "LineString");
            ++edges;
            seen += f["properties"]["label"] == "seen";
        }
        if (kind == "free_space") {
            EXPECT_EQ(f["geometry"]["type"], "Polygon");
            const auto& outer = f["geometry"]["coordinates"][0];
            EXPECT_EQ(outer.front(), outer.back());  // closed, as RFC 7946 wants
            ++polygons;
        }
    }
    EXPECT_EQ(polygons, 2);
    EXPECT_EQ(edges, 4 + 4 + 3);
    EXPECT_EQ(seen, 2 + 3);
    EXPECT_EQ(doc["ariadne_map"]["frame"], "map");
}

TEST(GeoJson, FileRoundTrip) {
    const auto path =
        std::filesystem::temp_directory_path() / "ariadne_mapping_geojson_test.geojson";
    ASSERT_EQ(WriteGeoJsonFile(path, SampleMap()), "");
    const auto back = ReadGeoJsonFile(path);
    ASSERT_TRUE(back.ok) << back.error;
    ExpectSameMap(SampleMap(), back.map);
    std::filesystem::remove(path);
    const auto missing = ReadGeoJsonFile(path);
    EXPECT_FALSE(missing.ok);
    EXPECT_NE(missing.error.find(path.string()), std::string::npos);
}

/// Each corruption is reported with the JSON pointer of the offending value.
TEST(GeoJson, MalformedInputGivesTheJsonPointer) {
    const json good = json::parse(WriteGeoJson(SampleMap()));
    const auto expect_error = [&](const std::function<void(json&)>& corrupt,
                                  const std::string& where, const std::string& what) {
        json doc = good;
        corrupt(doc);
        const auto r = ReadGeoJson(doc.dump());
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.error.rfind(where + ": ", 0), 0u) << r.error;
        EXPECT_NE(r.error.find(what), std::string::npos) << r.error;
    };
    expect_error([](json& d) { d["type"] = "Feature"; }, "/type", "FeatureCollection");
    expect_error([](json& d) { d.erase("ariadne_map"); }, "/", "ariadne_map");
    expect_error([](json& d) { d["ariadne_map"]["version"] = 7; }, "/ariadne_map/version",
                 "unsupported");
    expect_error([](json& d) { d["ariadne_map"]["slices"][0]["half_thickness_m"] = -1; },
                 "/ariadne_map/slices/0/half_thickness_m", "positive");
    expect_error([](json& d) { d["features"][0]["geometry"]["coordinates"][0][2][1] = "x"; },
                 "/features/0/geometry/coordinates/0/2/1", "number");
    expect_error(
        [](json& d) { d["features"][0]["geometry"]["coordinates"][0][1] = json::array({1.0}); },
        "/features/0/geometry/coordinates/0/1", "[x, y]");
    expect_error([](json& d) { d["features"][0]["geometry"]["coordinates"][0].erase(4); },
                 "/features/0/geometry/coordinates/0", "not closed");
    expect_error([](json& d) { d["features"][0]["properties"]["edge_labels"][1][2] = "maybe"; },
                 "/features/0/properties/edge_labels/1/2", "\"seen\" or \"unseen\"");
    expect_error([](json& d) { d["features"][0]["properties"]["edge_labels"][0].erase(0); },
                 "/features/0/properties/edge_labels/0", "labels for 4 edges");
    expect_error([](json& d) { d["features"][0]["properties"]["slice"] = 5; },
                 "/features/0/properties/slice", "not among");
    expect_error([](json& d) { d["features"][1]["properties"]["polygon"] = 3; },
                 "/features/1/properties/polygon", "expected polygon index 1");
    expect_error(
        [](json& d) {
            auto& ring = d["features"][0]["geometry"]["coordinates"][1];
            std::reverse(ring.begin(), ring.end());
        },
        "/features/0/geometry/coordinates/1", "clockwise");
    expect_error([](json& d) { d["features"][2]["properties"]["label"] = "unseen"; },
                 "/features/2/properties/label", "differs");
    expect_error([](json& d) { d["features"][3]["geometry"]["coordinates"][1][0] = 99.0; },
                 "/features/3/geometry/coordinates", "differs");
    expect_error([](json& d) { d["features"].erase(5); }, "/features", "edge features");
    expect_error([](json& d) { d["features"][4]["properties"]["kind"] = "door"; },
                 "/features/4/properties/kind", "unknown kind");
    const auto broken = ReadGeoJson("{\"type\": \"FeatureCollection\",\n \"features\": [}");
    EXPECT_FALSE(broken.ok);
    EXPECT_NE(broken.error.find("line 2"), std::string::npos) << broken.error;
}

}  // namespace
}  // namespace ariadne::mapping
