#include "mapping/GeoJsonParse.hpp"

#include <cmath>

namespace ariadne::mapping::geojson {

using nlohmann::json;

void Fail(const std::string& pointer, const std::string& message) {
    throw GeoJsonError{pointer.empty() ? "/" : pointer, message};
}

const json& Member(const json& object, const std::string& pointer, const char* key) {
    if (!object.is_object())
        Fail(pointer, "expected an object, found " + std::string(object.type_name()));
    const auto it = object.find(key);
    if (it == object.end()) Fail(pointer, std::string("missing member \"") + key + "\"");
    return *it;
}

double Number(const json& j, const std::string& pointer) {
    if (!j.is_number()) Fail(pointer, "expected a number, found " + std::string(j.type_name()));
    const double v = j.get<double>();
    if (!std::isfinite(v)) Fail(pointer, "expected a finite number");
    return v;
}

std::size_t Index(const json& j, const std::string& pointer) {
    if (!j.is_number_unsigned()) Fail(pointer, "expected a non-negative integer");
    return j.get<std::size_t>();
}

std::string String(const json& j, const std::string& pointer) {
    if (!j.is_string()) Fail(pointer, "expected a string, found " + std::string(j.type_name()));
    return j.get<std::string>();
}

const json& Array(const json& j, const std::string& pointer) {
    if (!j.is_array()) Fail(pointer, "expected an array, found " + std::string(j.type_name()));
    return j;
}

void Expect(const json& object, const std::string& pointer, const char* key, const char* value) {
    const std::string found = String(Member(object, pointer, key), pointer + "/" + key);
    if (found != value) {
        Fail(pointer + "/" + key,
             "expected \"" + std::string(value) + "\", found \"" + found + "\"");
    }
}

geometry::EdgeLabel Label(const json& j, const std::string& pointer) {
    const std::string s = String(j, pointer);
    if (s == "seen") return geometry::EdgeLabel::kSeen;
    if (s == "unseen") return geometry::EdgeLabel::kUnseen;
    Fail(pointer, "expected \"seen\" or \"unseen\", found \"" + s + "\"");
}

Eigen::Vector2d Position(const json& j, const std::string& pointer) {
    if (!j.is_array() || j.size() != 2) Fail(pointer, "expected a position [x, y] in metres");
    return {Number(j[0], pointer + "/0"), Number(j[1], pointer + "/1")};
}

}  // namespace ariadne::mapping::geojson
