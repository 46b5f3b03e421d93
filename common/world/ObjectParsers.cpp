#include "world/ObjectParsers.hpp"

#include <sstream>

#include "world/Importers.hpp"
#include "world/ShapeParsers.hpp"

// GCC 12 at -O3 reports std::optional values read after has_value() checks as maybe
// uninitialized (a known false positive); every read below follows such a check.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace ariadne::world {
namespace {

std::filesystem::path Resolve(const std::filesystem::path& base_dir, const std::string& file) {
    const std::filesystem::path p(file);
    return p.is_absolute() ? p : base_dir / p;
}

bool ParseMesh(YamlReader& r, const YamlField& f, const std::filesystem::path& base_dir,
               WorldBuilder& builder) {
    r.CheckKeys(f, {"file", "scale", "position", "yaw", "up", "name", "reflectance"});
    const auto info = ParseInfo(r, f);
    const auto file_field = r.Required(f, "file", "a mesh file path relative to the world file");
    const auto file = file_field ? r.String(*file_field, "a mesh file path") : std::nullopt;
    const auto scale_field = r.Required(f, "scale", "a positive scale factor");
    const auto scale = scale_field ? r.Positive(*scale_field, "") : std::nullopt;
    const auto position = RequiredNumbers(r, f, "position", 3, "[x, y, z] in m");
    const auto yaw = RequiredNumber(r, f, "yaw", "a yaw in degrees");
    const auto up_field = r.Optional(f, "up");
    const auto up = up_field ? r.Choice(*up_field, {"z", "y"}) : std::optional<std::string>("z");
    if (!info || !file || !scale || !position || !yaw || !up) return false;
    MeshImportResult mesh = ImportMesh(Resolve(base_dir, *file));
    if (!mesh.error.empty()) {
        r.Error(*file_field, mesh.error);
        return false;
    }
    MeshSpec spec;
    spec.vertices = std::move(mesh.vertices);
    spec.triangles = std::move(mesh.triangles);
    spec.scale = *scale;
    spec.position = {(*position)[0], (*position)[1], (*position)[2]};
    spec.yaw_deg = *yaw;
    spec.y_up = *up == "y";
    builder.AddMesh(spec, *info);
    return true;
}

std::optional<OccupancyThresholds> ParseThresholds(YamlReader& r, const YamlField& f) {
    const auto occ_field = r.Required(f, "occupied_thresh", "a probability in [0, 1]");
    const auto occ = occ_field ? r.InRange(*occ_field, 0.0, 1.0, "") : std::nullopt;
    const auto free_field = r.Required(f, "free_thresh", "a probability in [0, 1]");
    const auto free = free_field ? r.InRange(*free_field, 0.0, 1.0, "") : std::nullopt;
    const auto negate_field = r.Required(f, "negate", "true or false");
    const auto negate = negate_field ? r.Bool(*negate_field) : std::nullopt;
    const auto unknown_field = r.Optional(f, "unknown");
    const auto unknown = unknown_field ? r.Choice(*unknown_field, {"occupied", "free"})
                                       : std::optional<std::string>("occupied");
    if (!occ || !free || !negate || !unknown) return std::nullopt;
    if (*free > *occ) {
        std::ostringstream msg;
        msg << "expected free_thresh <= occupied_thresh, got " << *free << " > " << *occ;
        r.Error(*free_field, msg.str());
        return std::nullopt;
    }
    return OccupancyThresholds{*occ, *free, *negate, *unknown == "occupied"};
}

bool ParseOccupancyMap(YamlReader& r, const YamlField& f, const std::filesystem::path& base_dir,
                       WorldBuilder& builder) {
    r.CheckKeys(f, {"image", "resolution", "origin", "occupied_thresh", "free_thresh", "negate",
                    "unknown", "height", "name", "reflectance"});
    const auto info = ParseInfo(r, f);
    const auto image_field = r.Required(f, "image", "a PGM or PNG path relative to the world file");
    const auto image = image_field ? r.String(*image_field, "an image file path") : std::nullopt;
    const auto res = RequiredPositive(r, f, "resolution", "m per pixel");
    const auto origin = RequiredNumbers(r, f, "origin", 3, "[x, y, yaw] in m and degrees");
    const auto thresholds = ParseThresholds(r, f);
    const auto height = RequiredPositive(r, f, "height", "m");
    if (!info || !image || !res || !origin || !thresholds || !height) return false;
    OccupancyImportResult decoded = ImportOccupancyImage(Resolve(base_dir, *image), *thresholds);
    if (!decoded.error.empty()) {
        r.Error(*image_field, decoded.error);
        return false;
    }
    OccupancyMapSpec spec;
    spec.width = decoded.width;
    spec.height_px = decoded.height_px;
    spec.occupied = std::move(decoded.occupied);
    spec.resolution_m = *res;
    spec.origin = {(*origin)[0], (*origin)[1], (*origin)[2]};
    spec.height_m = *height;
    builder.AddOccupancyMap(spec, *info);
    return true;
}

}  // namespace

bool ParseObject(YamlReader& reader, const YamlField& entry, const std::filesystem::path& base_dir,
                 WorldBuilder& builder) {
    const std::string expected =
        "a map with exactly one key: walls, box, cylinder, prism, table, "
        "mesh or occupancy_map";
    if (!entry.node.IsMap() || entry.node.size() != 1) {
        reader.Error(entry, "expected " + expected + ", got " +
                                (entry.node.IsMap() ? std::to_string(entry.node.size()) + " keys"
                                                    : Describe(entry.node)));
        return false;
    }
    reader.CheckKeys(entry,
                     {"walls", "box", "cylinder", "prism", "table", "mesh", "occupancy_map"});
    const std::string kind = entry.node.begin()->first.Scalar();
    const auto body = reader.Optional(entry, kind);
    if (!body || !reader.ExpectMap(*body, "a map of the " + kind + "'s keys")) return false;
    if (kind == "walls") return ParseWalls(reader, *body, builder);
    if (kind == "box") return ParseBox(reader, *body, builder);
    if (kind == "cylinder") return ParseCylinder(reader, *body, builder);
    if (kind == "prism") return ParsePrism(reader, *body, builder);
    if (kind == "table") return ParseTable(reader, *body, builder);
    if (kind == "mesh") return ParseMesh(reader, *body, base_dir, builder);
    if (kind == "occupancy_map") return ParseOccupancyMap(reader, *body, base_dir, builder);
    return false;  // unknown kind: CheckKeys reported it
}

}  // namespace ariadne::world
