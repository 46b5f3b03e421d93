#include "planning/BoxesJson.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "geometry/Angles.hpp"

namespace ariadne::planning {
namespace {

using nlohmann::json;

// The line on which the index-th object inside the top-level "boxes" array opens: objects that
// open at bracket depth 2 (top-level object, then the array), strings skipped.
std::size_t LineOfBox(std::string_view text, std::size_t index) {
    std::size_t line = 1, depth = 0, seen = 0;
    bool in_string = false, escaped = false;
    for (const char ch : text) {
        if (ch == '\n') ++line;
        if (in_string) {
            if (escaped) {
                escaped = false;
            } else if (ch == '\\') {
                escaped = true;
            } else if (ch == '"') {
                in_string = false;
            }
            continue;
        }
        if (ch == '"') in_string = true;
        if (ch == '{' && depth == 2 && seen++ == index) return line;
        if (ch == '{' || ch == '[') ++depth;
        if (ch == '}' || ch == ']') --depth;
    }
    return line;
}

class Reader {
  public:
    Reader(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}
    BoxesReadResult Run();

  private:
    void Fail(std::size_t line, const std::string& what) {
        result_.errors.push_back(source_ + ":" + std::to_string(line) + ": " + what);
    }
    bool ReadVector3(const json& box, const char* key, const std::string& where, std::size_t line,
                     bool positive, Eigen::Vector3d& out);
    void ReadBox(const json& box, std::size_t index);

    std::string_view text_;
    std::string source_;
    BoxesReadResult result_;
};

bool Reader::ReadVector3(const json& box, const char* key, const std::string& where,
                         std::size_t line, bool positive, Eigen::Vector3d& out) {
    const auto it = box.find(key);
    const bool shaped = it != box.end() && it->is_array() && it->size() == 3;
    for (std::size_t k = 0; shaped && k < 3; ++k) {
        if (!(*it)[k].is_number()) break;
        out[static_cast<Eigen::Index>(k)] = (*it)[k].get<double>();
        if (!std::isfinite(out[k]) || (positive && !(out[k] > 0.0))) break;
        if (k == 2) return true;
    }
    Fail(line, where + "." + key + ": expected 3 " + (positive ? "numbers > 0" : "finite numbers"));
    return false;
}

void Reader::ReadBox(const json& box, std::size_t index) {
    const std::string where = "boxes[" + std::to_string(index) + "]";
    const std::size_t line = LineOfBox(text_, index);
    if (!box.is_object()) return Fail(line, where + ": expected an object");
    for (const auto& [key, value] : box.items()) {
        if (key != "name" && key != "center" && key != "size" && key != "yaw") {
            Fail(line, where + ": unknown key '" + key + "' (known: name, center, size, yaw)");
        }
    }
    Eigen::Vector3d center, size;
    const bool ok_center = ReadVector3(box, "center", where, line, false, center);
    const bool ok_size = ReadVector3(box, "size", where, line, true, size);
    double yaw_deg = 0.0;
    if (const auto it = box.find("yaw"); it != box.end()) {
        if (!it->is_number() || !std::isfinite(it->get<double>())) {
            return Fail(line, where + ".yaw: expected a finite number of degrees");
        }
        yaw_deg = it->get<double>();
    }
    std::string name;
    if (const auto it = box.find("name"); it != box.end()) {
        if (!it->is_string()) return Fail(line, where + ".name: expected a string");
        name = it->get<std::string>();
    }
    if (!ok_center || !ok_size) return;
    geometry::OrientedBox out;
    out.center_xy = center.head<2>();
    out.half_extent = 0.5 * size.head<2>();
    out.yaw_rad = geometry::DegToRad(yaw_deg);
    out.z_min_m = center.z() - 0.5 * size.z();
    out.z_max_m = center.z() + 0.5 * size.z();
    result_.boxes.push_back(out);
    result_.names.push_back(name);
}

BoxesReadResult Reader::Run() {
    json doc;
    try {
        doc = json::parse(text_);
    } catch (const json::parse_error& e) {
        result_.errors.push_back(source_ + ": " + e.what());
        return result_;
    }
    if (!doc.is_object()) {
        Fail(1, "expected an object with \"format\" and \"boxes\"");
        return result_;
    }
    for (const auto& [key, value] : doc.items()) {
        if (key != "format" && key != "boxes") Fail(1, "unknown top-level key '" + key + "'");
    }
    const auto format = doc.find("format");
    if (format == doc.end() || *format != "ariadne-boxes/1") {
        Fail(1, "format: expected \"ariadne-boxes/1\"");
    }
    const auto boxes = doc.find("boxes");
    if (boxes == doc.end() || !boxes->is_array()) {
        Fail(1, "boxes: expected an array of boxes");
        return result_;
    }
    for (std::size_t i = 0; i < boxes->size(); ++i) ReadBox((*boxes)[i], i);
    if (!result_.errors.empty()) {
        result_.boxes.clear();
        result_.names.clear();
    }
    return result_;
}

}  // namespace

BoxesReadResult ParseBoxesJson(std::string_view text, const std::string& source_name) {
    return Reader(text, source_name).Run();
}

BoxesReadResult ReadBoxesJson(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        BoxesReadResult result;
        result.errors.push_back(path.string() + ": cannot open the file");
        return result;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return ParseBoxesJson(text.str(), path.string());
}

}  // namespace ariadne::planning
