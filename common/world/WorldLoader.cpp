#include "world/WorldLoader.hpp"

#include <fstream>
#include <sstream>

#include "geometry/Angles.hpp"
#include "world/CollisionChecker.hpp"
#include "world/ObjectParsers.hpp"
#include "world/ShapeParsers.hpp"
#include "world/WorldBuilder.hpp"

namespace ariadne::world {
namespace {

constexpr std::string_view kFormat = "ariadne-world/1";

struct Header {
    std::string name;
    std::string description;
    geometry::Pose2 start;
    YamlField start_field;
    double default_reflectance = 0.5;
    bool floor = true;
    std::optional<double> ceiling;
};

bool ParseFormat(YamlReader& r, const YamlField& root) {
    const auto field = r.Required(root, "format", "the string " + std::string(kFormat));
    if (!field) return false;
    if (!field->node.IsScalar() || field->node.Scalar() != kFormat) {
        r.Error(*field,
                "expected exactly '" + std::string(kFormat) + "', got " + Describe(field->node));
        return false;
    }
    return true;
}

std::optional<YamlField> ParseStart(YamlReader& r, const YamlField& root, geometry::Pose2& start) {
    const auto robot = r.Required(root, "robot", "a map with the robot's start: [x, y, yaw]");
    if (!robot || !r.ExpectMap(*robot, "a map with the robot's start: [x, y, yaw]"))
        return std::nullopt;
    r.CheckKeys(*robot, {"start"});
    const auto field = r.Required(*robot, "start", "[x, y, yaw] in m and degrees");
    const auto xyyaw = field ? r.Numbers(*field, 3, "[x, y, yaw] in m and degrees") : std::nullopt;
    if (!xyyaw) return std::nullopt;
    start = {(*xyyaw)[0], (*xyyaw)[1], geometry::WrapToPi(geometry::DegToRad((*xyyaw)[2]))};
    return field;
}

std::optional<Header> ParseHeader(YamlReader& r, const YamlField& root) {
    Header h;
    bool ok = ParseFormat(r, root);
    const auto name = r.Required(root, "name", "the world's name");
    const auto name_value = name ? r.String(*name, "the world's name (string)") : std::nullopt;
    ok = ok && name_value.has_value();
    if (name_value) h.name = *name_value;
    if (const auto d = r.Optional(root, "description")) {
        const auto text = r.String(*d, "a description (string)");
        ok = ok && text.has_value();
        if (text) h.description = *text;
    }
    const auto start_field = ParseStart(r, root, h.start);
    ok = ok && start_field.has_value();
    if (start_field) h.start_field = *start_field;
    if (const auto f = r.Optional(root, "default_reflectance")) {
        const auto v = r.InRange(*f, 0.0, 1.0, "reflectance");
        ok = ok && v.has_value();
        if (v) h.default_reflectance = *v;
    }
    if (const auto f = r.Optional(root, "floor")) {
        const auto v = r.Bool(*f);
        ok = ok && v.has_value();
        if (v) h.floor = *v;
    }
    if (const auto f = r.Optional(root, "ceiling")) {
        h.ceiling = r.Positive(*f, "m above the floor");
        ok = ok && h.ceiling.has_value();
    }
    if (!ok) return std::nullopt;
    return h;
}

std::string StartText(const geometry::Pose2& pose) {
    std::ostringstream out;
    out.precision(3);
    out << "(" << pose.x_m << ", " << pose.y_m << ", " << geometry::RadToDeg(pose.yaw_rad)
        << " deg)";
    return out.str();
}

}  // namespace

std::string WorldLoadResult::ErrorText() const {
    std::string text;
    for (const auto& e : errors) text += e.ToString() + "\n";
    return text;
}

std::vector<std::string> CheckRobotStart(const World& world, const geometry::Pose2& T_world_robot) {
    std::vector<std::string> problems;
    const CollisionChecker checker(world);
    const RobotBody body;
    for (const int index : checker.CollidingObjects(RobotFootprint(T_world_robot, body))) {
        const WorldObject& o = world.objects[static_cast<std::size_t>(index)];
        std::ostringstream msg;
        msg << "the robot's " << body.length_m << " x " << body.width_m << " m footprint at "
            << StartText(T_world_robot) << " intersects " << KindName(o.kind) << " '" << o.name
            << "'";
        if (o.file_index >= 0) msg << " (objects[" << o.file_index << "])";
        problems.push_back(msg.str());
    }
    if (!world.enclosures.empty()) {
        bool inside = false;
        for (const auto& ring : world.enclosures) {
            inside = inside || geometry::PointInRing(ring, T_world_robot.Translation());
        }
        if (!inside) {
            problems.push_back("the robot's start " + StartText(T_world_robot) +
                               " lies outside every wall (not inside any closed walls polyline or "
                               "occupancy map)");
        }
    }
    return problems;
}

WorldLoadResult LoadWorldText(const std::string& yaml, const std::filesystem::path& base_dir,
                              const std::string& display_name) {
    WorldLoadResult result;
    YamlReader r(display_name, &result.errors);
    try {
        const auto root = r.Parse(yaml);
        if (!root ||
            !r.ExpectMap(*root, "a world file (a map with format, name, robot, objects)")) {
            return result;
        }
        r.CheckKeys(*root, {"format", "name", "description", "robot", "default_reflectance",
                            "floor", "ceiling", "objects"});
        const auto header = ParseHeader(r, *root);
        const auto objects = r.Required(*root, "objects", "a sequence of objects (may be empty)");
        const bool have_objects =
            objects && r.ExpectSequence(*objects, "a sequence of objects (write [] for none)");
        // Objects are checked even when the header has problems, to report everything at once.
        const Header h = header.value_or(Header{});
        WorldBuilder builder(h.name, h.start);
        builder.SetDescription(h.description);
        builder.SetDefaultReflectance(h.default_reflectance);
        builder.SetFloor(h.floor);
        builder.SetCeiling(h.ceiling);
        for (std::size_t i = 0; have_objects && i < objects->node.size(); ++i) {
            ParseObject(r, r.Element(*objects, i), base_dir, builder);
        }
        if (!result.errors.empty()) return result;
        World world = builder.Finish();
        for (const auto& problem : CheckRobotStart(world, h.start)) r.Error(h.start_field, problem);
        if (!result.errors.empty()) return result;
        result.world = std::move(world);
    } catch (const std::exception& e) {
        result.errors.push_back(
            {display_name, 0, 0, "", std::string("cannot load the world: ") + e.what()});
        result.world.reset();
    }
    return result;
}

WorldLoadResult LoadWorldFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        WorldLoadResult result;
        result.errors.push_back(
            {file.string(), 0, 0, "", "cannot open the world file (missing or unreadable)"});
        return result;
    }
    std::ostringstream text;
    text << in.rdbuf();
    WorldLoadResult result = LoadWorldText(text.str(), file.parent_path(), file.string());
    if (result.world) result.world->source_file = file;
    return result;
}

}  // namespace ariadne::world
