#include "evaluation/RunFiles.hpp"

#include <fstream>
#include <sstream>

#include "io/PlyReader.hpp"
#include "mapping/GeoJson.hpp"

namespace ariadne::evaluation {

namespace {

using Json = nlohmann::json;

// Reads a pose object {x_m, y_m, yaw_rad}; empty on success, else what is wrong.
std::string ReadPose(const Json& j, const std::string& where, geometry::Pose2* pose) {
    if (!j.is_object()) return where + ": expected an object {x_m, y_m, yaw_rad}";
    double* fields[] = {&pose->x_m, &pose->y_m, &pose->yaw_rad};
    const char* names[] = {"x_m", "y_m", "yaw_rad"};
    for (int i = 0; i < 3; ++i) {
        if (!j.contains(names[i]) || !j.at(names[i]).is_number()) {
            return where + "/" + names[i] + ": missing or not a number";
        }
        *fields[i] = j.at(names[i]).get<double>();
    }
    return {};
}

std::string ReadScan(const Json& row, const std::string& where, ScanPoses* scan) {
    if (!row.is_object()) return where + ": expected an object";
    if (!row.contains("index") || !row.at("index").is_number_unsigned()) {
        return where + "/index: missing or not a non-negative integer";
    }
    scan->index = row.at("index").get<std::size_t>();
    if (!row.contains("registered_pose")) return where + "/registered_pose: missing";
    std::string e =
        ReadPose(row.at("registered_pose"), where + "/registered_pose", &scan->T_map_robot);
    if (!e.empty()) return e;
    if (!row.contains("true_pose")) return where + "/true_pose: missing (null when unknown)";
    if (row.at("true_pose").is_null()) return {};
    geometry::Pose2 truth;
    e = ReadPose(row.at("true_pose"), where + "/true_pose", &truth);
    if (e.empty()) scan->T_world_robot = truth;
    return e;
}

std::optional<std::string> ReadText(const std::filesystem::path& path, std::string* text) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return path.string() + ": cannot open (missing or unreadable)";
    std::ostringstream buffer;
    buffer << in.rdbuf();
    *text = buffer.str();
    return std::nullopt;
}

}  // namespace

std::vector<std::string> ParseReport(const std::string& text, const std::string& name,
                                     nlohmann::json* report, std::vector<ScanPoses>* scans) {
    Json j;
    try {
        j = Json::parse(text);  // the parser's message names the line and column
    } catch (const Json::parse_error& e) {
        return {name + ": not valid JSON: " + e.what()};
    }
    if (!j.is_object()) return {name + ": expected a JSON object at the top level"};
    std::vector<std::string> errors;
    if (!j.contains("summary") || !j.at("summary").is_object()) {
        errors.push_back(name + ": /summary: missing or not an object");
    }
    if (!j.contains("scans") || !j.at("scans").is_array()) {
        errors.push_back(name + ": /scans: missing or not an array");
        return errors;
    }
    scans->clear();
    for (std::size_t i = 0; i < j.at("scans").size(); ++i) {
        ScanPoses scan;
        const std::string e = ReadScan(j.at("scans")[i], "/scans/" + std::to_string(i), &scan);
        if (!e.empty()) {
            errors.push_back(name + ": " + e);
            continue;
        }
        scans->push_back(scan);
    }
    if (errors.empty()) *report = std::move(j);
    return errors;
}

RunFilesResult ReadRunFiles(const std::filesystem::path& dir) {
    RunFilesResult r;
    if (!std::filesystem::is_directory(dir)) {
        r.errors.push_back(dir.string() + ": not a folder (expected an `ariadne explore` output)");
        return r;
    }
    std::string text;
    const std::filesystem::path report = dir / "report.json";
    if (auto e = ReadText(report, &text)) {
        r.errors.push_back(*e);
    } else {
        for (auto& m : ParseReport(text, report.string(), &r.files.report, &r.files.scans))
            r.errors.push_back(std::move(m));
    }
    mapping::GeoJsonReadResult map = mapping::ReadGeoJsonFile(dir / "map.geojson");
    if (!map.ok) {
        r.errors.push_back(map.error);
    } else if (map.map.slices.empty()) {
        r.errors.push_back((dir / "map.geojson").string() + ": the map has no slice");
    } else {
        r.files.map = std::move(map.map);
    }
    const io::CloudReadResult cloud = io::ReadPly(dir / "cloud.ply");
    if (!cloud.ok()) {
        r.errors.push_back(cloud.error);
    } else {
        r.files.cloud = cloud.cloud.points;
    }
    TrajectoryCsvResult trajectory = ReadTrajectoryCsv(dir / "trajectory.csv");
    if (!trajectory.ok()) {
        r.errors.push_back(trajectory.error);
    } else {
        r.files.trajectory = std::move(trajectory.rows);
    }
    return r;
}

}  // namespace ariadne::evaluation
