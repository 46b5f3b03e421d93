#include <gtest/gtest.h>

#include "WorldTestUtil.hpp"
#include "world/WorldLoader.hpp"

namespace ariadne::world {
namespace {

using test::Load;
using test::RoomHeader;

struct Position {
    int line = 0;
    int column = 0;
};

// 1-based line and column of the n-th occurrence of `needle` in `text`.
Position Find(const std::string& text, const std::string& needle, int occurrence = 1) {
    std::size_t at = std::string::npos;
    for (int k = 0; k < occurrence; ++k)
        at = text.find(needle, at == std::string::npos ? 0 : at + 1);
    EXPECT_NE(at, std::string::npos) << "test bug: '" << needle << "' not in the YAML";
    Position p{1, 1};
    for (std::size_t i = 0; i < at; ++i) {
        if (text[i] == '\n') {
            ++p.line;
            p.column = 1;
        } else {
            ++p.column;
        }
    }
    return p;
}

// Loads yaml, expects it refused with exactly one error at `where` for `key_path` whose
// message contains `text`, and the formatted message to carry file:line:column and key.
void ExpectRefused(const std::string& yaml, const Position& where, const std::string& key_path,
                   const std::string& text) {
    const WorldLoadResult result = Load(yaml);
    EXPECT_FALSE(result.ok());
    ASSERT_EQ(result.errors.size(), 1u) << result.ErrorText();
    const YamlError& e = result.errors.front();
    EXPECT_EQ(e.file, "test.yaml");
    EXPECT_EQ(e.line, where.line) << e.ToString();
    EXPECT_EQ(e.column, where.column) << e.ToString();
    EXPECT_EQ(e.key_path, key_path) << e.ToString();
    EXPECT_NE(e.message.find(text), std::string::npos) << e.ToString();
    const std::string prefix = "test.yaml:" + std::to_string(where.line) + ":" +
                               std::to_string(where.column) + ": " + key_path + ": ";
    EXPECT_EQ(e.ToString().rfind(prefix, 0), 0u) << e.ToString();
}

TEST(WorldLoader, LoadsTheSpecExampleShapes) {
    const std::string yaml = RoomHeader(
        "      reflectance: 0.35\n"
        "      openings:\n"
        "        - {segment: 0, offset: 4.0, width: 1.2, bottom: 0.0, top: 2.2}\n"
        "  - box: {center: [5, 5, 0.4], size: [1.0, 2.0, 0.8], yaw: 30, name: crate}\n"
        "  - cylinder: {center: [8, 6], radius: 0.4, bottom: 0.0, top: 3.0}\n"
        "  - prism: {polygon: [[1, 5], [2, 5], [1.5, 6]], bottom: 0.0, top: 1.0}\n"
        "  - table: {center: [7, 2.5], size: [1.6, 0.8], height: 1.05, top_thickness: 0.04,\n"
        "            leg_radius: 0.03, leg_inset: 0.25, yaw: 0}\n");
    const WorldLoadResult result = Load(yaml);
    ASSERT_TRUE(result.ok()) << result.ErrorText();
    const World& w = *result.world;
    EXPECT_EQ(w.name, "test_room");
    ASSERT_EQ(w.objects.size(), 7u);  // 5 objects + floor + ceiling
    EXPECT_EQ(w.objects[0].kind, ObjectKind::kWalls);
    EXPECT_FLOAT_EQ(w.objects[0].reflectance, 0.35F);
    EXPECT_EQ(w.objects[1].name, "crate");
    EXPECT_EQ(w.objects[2].name, "cylinder_2");
    EXPECT_FLOAT_EQ(w.objects[2].reflectance, 0.5F);  // default_reflectance
    EXPECT_EQ(w.objects[4].kind, ObjectKind::kTable);
    EXPECT_EQ(w.objects[5].kind, ObjectKind::kFloor);
    EXPECT_EQ(w.objects[6].kind, ObjectKind::kCeiling);
    EXPECT_EQ(w.floor_index, 5);
    EXPECT_EQ(w.ceiling_index, 6);
    ASSERT_TRUE(w.ceiling_m.has_value());
    EXPECT_DOUBLE_EQ(*w.ceiling_m, 3.0);
    EXPECT_NEAR(w.robot_start.x_m, 2.0, 1e-12);
    // Box: exact oriented box; table: top + 4 legs as parts.
    EXPECT_NEAR(w.objects[1].bounding_box.half_extent.x(), 0.5, 1e-12);
    EXPECT_NEAR(w.objects[1].bounding_box.z_max_m, 0.8, 1e-12);
    EXPECT_EQ(w.objects[4].part_boxes.size(), 5u);
    EXPECT_EQ(w.objects[4].cylinders.size(), 4u);
    EXPECT_EQ(w.mesh.triangles.size(), w.mesh.triangle_object.size());
    for (const auto& o : w.objects) {
        if (o.kind == ObjectKind::kFloor || o.kind == ObjectKind::kCeiling) continue;
        EXPECT_GT(o.triangle_count, 0u) << o.name;
    }
}

TEST(WorldLoader, RefusesAMissingRequiredKey) {
    const std::string yaml = RoomHeader("  - box: {center: [5, 5, 0.4], yaw: 30}\n");
    ExpectRefused(yaml, Find(yaml, "{center"), "objects[1].box.size",
                  "missing required key 'size'");
}

TEST(WorldLoader, RefusesAWrongType) {
    const std::string yaml = RoomHeader("  - box: {center: [5, 5, 0.4], size: big}\n");
    ExpectRefused(yaml, Find(yaml, "big"), "objects[1].box.size",
                  "expected sizes [x, y, z] in m (3 numbers), got 'big'");
}

TEST(WorldLoader, RefusesANegativeSize) {
    const std::string yaml = RoomHeader("  - box: {center: [5, 5, 0.4], size: [1, -2, 0.8]}\n");
    ExpectRefused(yaml, Find(yaml, "-2"), "objects[1].box.size[1]",
                  "expected a positive size (m), got -2 (negative)");
}

TEST(WorldLoader, RefusesAZeroRadius) {
    const std::string yaml =
        RoomHeader("  - cylinder: {center: [8, 6], radius: 0, bottom: 0, top: 3}\n");
    ExpectRefused(yaml, Find(yaml, "0, bottom"), "objects[1].cylinder.radius",
                  "expected a positive number (m), got '0' (zero)");
}

TEST(WorldLoader, RefusesAZeroThickness) {
    std::string yaml = RoomHeader();
    yaml.replace(yaml.find("thickness: 0.2"), 14, "thickness: 0.0");
    Position at = Find(yaml, "thickness: 0.0");
    at.column += 11;
    ExpectRefused(yaml, at, "objects[0].walls.thickness", "positive number (m), got '0.0' (zero)");
}

TEST(WorldLoader, RefusesANegativeHeight) {
    const std::string yaml =
        RoomHeader("  - prism: {polygon: [[1, 5], [2, 5], [1.5, 6]], bottom: 1.0, top: 0.5}\n");
    ExpectRefused(yaml, Find(yaml, "0.5}"), "objects[1].prism.top", "expected top above bottom");
}

TEST(WorldLoader, RefusesANegativeWallHeight) {
    std::string yaml = RoomHeader();
    yaml.replace(yaml.find("height: 3.0"), 11, "height: -3.0");
    ExpectRefused(yaml, Find(yaml, "-3.0"), "objects[0].walls.height",
                  "expected a positive number (m), got '-3.0' (negative)");
}

TEST(WorldLoader, RefusesAWallWithOnePoint) {
    const std::string yaml =
        RoomHeader("  - walls: {points: [[1, 1]], height: 2, thickness: 0.1}\n");
    ExpectRefused(yaml, Find(yaml, "[[1, 1]]"), "objects[1].walls.points", "at least 2 points");
}

TEST(WorldLoader, RefusesAnOpeningPastTheEndOfItsSegment) {
    const std::string yaml = RoomHeader(
        "      openings:\n"
        "        - {segment: 1, offset: 7.5, width: 1.2, bottom: 0.0, top: 2.2}\n");
    ExpectRefused(yaml, Find(yaml, "7.5"), "objects[0].walls.openings[0].offset",
                  "the opening lies outside its segment: offset 7.5 + width 1.2 m exceeds segment "
                  "1's length 8 m");
}

TEST(WorldLoader, RefusesAnOpeningOnAMissingSegment) {
    const std::string yaml = RoomHeader(
        "      openings:\n"
        "        - {segment: 4, offset: 1.0, width: 1.2, bottom: 0.0, top: 2.2}\n");
    ExpectRefused(yaml, Find(yaml, "4, offset"), "objects[0].walls.openings[0].segment",
                  "segment 4 does not exist (expected 0..3)");
}

TEST(WorldLoader, RefusesAnOpeningTallerThanTheWall) {
    const std::string yaml = RoomHeader(
        "      openings:\n"
        "        - {segment: 0, offset: 1.0, width: 1.2, bottom: 0.0, top: 3.5}\n");
    ExpectRefused(yaml, Find(yaml, "3.5"), "objects[0].walls.openings[0].top",
                  "the opening is taller than the wall: top 3.5 m > wall height 3 m");
}

TEST(WorldLoader, RefusesASelfIntersectingPrism) {
    const std::string yaml =
        RoomHeader("  - prism: {polygon: [[1, 4], [3, 6], [3, 4], [1, 6]], bottom: 0, top: 1}\n");
    ExpectRefused(yaml, Find(yaml, "[[1, 4]"), "objects[1].prism.polygon", "intersects itself");
}

TEST(WorldLoader, RefusesTableLegsOutsideTheTop) {
    const std::string yaml = RoomHeader(
        "  - table: {center: [7, 2.5], size: [1.6, 0.8], height: 1.05, top_thickness: 0.04,\n"
        "            leg_radius: 0.03, leg_inset: 0.01, yaw: 0}\n");
    ExpectRefused(yaml, Find(yaml, "0.01"), "objects[1].table.leg_inset",
                  "the legs would stand outside the top");
}

TEST(WorldLoader, RefusesReflectanceAboveOne) {
    const std::string yaml =
        RoomHeader("  - box: {center: [5, 5, 0.4], size: [1, 1, 0.8], reflectance: 1.5}\n");
    ExpectRefused(yaml, Find(yaml, "1.5"), "objects[1].box.reflectance",
                  "expected a number in [0, 1] (reflectance), got '1.5'");
}

TEST(WorldLoader, RefusesAnUnknownKey) {
    const std::string yaml =
        RoomHeader("  - box: {center: [5, 5, 0.4], size: [1, 1, 0.8], colour: red}\n");
    ExpectRefused(yaml, Find(yaml, "colour"), "objects[1].box.colour", "unknown key 'colour'");
}

TEST(WorldLoader, RefusesAnUnknownObjectKind) {
    const std::string yaml = RoomHeader("  - sphere: {center: [5, 5, 1], radius: 1}\n");
    ExpectRefused(yaml, Find(yaml, "sphere"), "objects[1].sphere", "unknown key 'sphere'");
}

TEST(WorldLoader, RefusesAWrongFormat) {
    std::string yaml = RoomHeader();
    yaml.replace(0, 23, "format: ariadne-world/2");
    ExpectRefused(yaml, Find(yaml, "ariadne-world/2"), "format",
                  "expected exactly 'ariadne-world/1'");
}

TEST(WorldLoader, RefusesAStartInsideAnObstacle) {
    std::string yaml =
        RoomHeader("  - box: {center: [2.5, 2.0, 0.5], size: [0.5, 0.5, 1.0], name: crate}\n");
    ExpectRefused(
        yaml, Find(yaml, "[2.0, 2.0, 0]"), "robot.start",
        "the robot's 0.8 x 0.6 m footprint at (2, 2, 0 deg) intersects box 'crate' (objects[1])");
}

TEST(WorldLoader, RefusesAStartOutsideEveryWall) {
    std::string yaml = RoomHeader();
    yaml.replace(yaml.find("[2.0, 2.0, 0]"), 13, "[12.0, 2.0, 0]");
    ExpectRefused(yaml, Find(yaml, "[12.0"), "robot.start", "lies outside every wall");
}

TEST(WorldLoader, RefusesInvalidYamlWithItsPosition) {
    const std::string yaml = RoomHeader("  - box: {center: [5, 5, 0.4], size: [1, 1, 0.8}\n");
    const WorldLoadResult result = Load(yaml);
    ASSERT_EQ(result.errors.size(), 1u) << result.ErrorText();
    EXPECT_EQ(result.errors[0].line, 12);
    EXPECT_NE(result.errors[0].message.find("invalid YAML"), std::string::npos);
}

TEST(WorldLoader, ReportsEveryProblemOfAFile) {
    const std::string yaml =
        "format: ariadne-world/1\n"
        "robot: {start: [1, 1, 0]}\n"
        "objects:\n"
        "  - box: {center: [5, 5, 0.4], size: [1, 0, 0.8]}\n"
        "  - cylinder: {center: [8, 6], radius: -1, bottom: 0, top: 3}\n";
    const WorldLoadResult result = Load(yaml);
    ASSERT_EQ(result.errors.size(), 3u) << result.ErrorText();
    EXPECT_EQ(result.errors[0].key_path, "name");
    EXPECT_EQ(result.errors[1].key_path, "objects[0].box.size[1]");
    EXPECT_EQ(result.errors[2].key_path, "objects[1].cylinder.radius");
}

TEST(WorldLoader, RefusesAMissingFile) {
    const WorldLoadResult result = LoadWorldFile("/nonexistent/world.yaml");
    ASSERT_EQ(result.errors.size(), 1u);
    EXPECT_EQ(result.errors[0].ToString(),
              "/nonexistent/world.yaml: cannot open the world file (missing or unreadable)");
}

TEST(WorldLoader, EmptyObjectListAndOpenSkyLoad) {
    const std::string yaml =
        "format: ariadne-world/1\nname: empty\nrobot: {start: [0, 0, 45]}\nfloor: false\nobjects: "
        "[]\n";
    const WorldLoadResult result = Load(yaml);
    ASSERT_TRUE(result.ok()) << result.ErrorText();
    EXPECT_TRUE(result.world->objects.empty());
    EXPECT_EQ(result.world->floor_index, -1);
    EXPECT_FALSE(result.world->ceiling_m.has_value());
    EXPECT_NEAR(result.world->robot_start.yaw_rad, std::numbers::pi / 4, 1e-12);
}

}  // namespace
}  // namespace ariadne::world
