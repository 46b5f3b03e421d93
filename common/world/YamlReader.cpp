#include "world/YamlReader.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace ariadne::world {
namespace {

std::string Unit(std::string_view unit) {
    return unit.empty() ? std::string() : " (" + std::string(unit) + ")";
}

std::string JoinWords(std::initializer_list<std::string_view> words) {
    std::string out;
    for (const auto& w : words) out += (out.empty() ? "" : ", ") + std::string(w);
    return out;
}

// Marks of null values point past them; report those at the key instead.
YAML::Mark ValueMark(const YAML::Node& value, const YAML::Mark& key_mark) {
    return value.IsNull() ? key_mark : value.Mark();
}

}  // namespace

std::string YamlError::ToString() const {
    std::ostringstream out;
    out << file;
    if (line > 0) out << ':' << line << ':' << column;
    out << ": ";
    if (!key_path.empty()) out << key_path << ": ";
    out << message;
    return out.str();
}

std::string Describe(const YAML::Node& node) {
    switch (node.Type()) {
        case YAML::NodeType::Null:
            return "nothing";
        case YAML::NodeType::Scalar:
            return "'" + node.Scalar() + "'";
        case YAML::NodeType::Sequence:
            return "a sequence";
        case YAML::NodeType::Map:
            return "a map";
        default:
            return "an undefined value";
    }
}

YamlReader::YamlReader(std::string file, std::vector<YamlError>* errors)
    : file_(std::move(file)), errors_(errors) {}

std::optional<YamlField> YamlReader::Parse(const std::string& text) {
    try {
        YamlField root{YAML::Load(text), "", YAML::Mark()};
        root.mark = root.node.IsNull() ? YAML::Mark() : root.node.Mark();
        return root;
    } catch (const YAML::Exception& e) {
        errors_->push_back(
            {file_, e.mark.line + 1, e.mark.column + 1, "", "invalid YAML: " + e.msg});
    }
    return std::nullopt;
}

void YamlReader::Error(const YAML::Mark& mark, const std::string& path,
                       const std::string& message) {
    const bool known = mark.line >= 0 && mark.pos >= 0;
    errors_->push_back(
        {file_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0, path, message});
}

void YamlReader::Error(const YamlField& field, const std::string& message) {
    Error(field.mark, field.path, message);
}

bool YamlReader::ExpectMap(const YamlField& field, std::string_view what) {
    if (field.node.IsMap()) return true;
    Error(field, "expected " + std::string(what) + ", got " + Describe(field.node));
    return false;
}

bool YamlReader::ExpectSequence(const YamlField& field, std::string_view what) {
    if (field.node.IsSequence()) return true;
    Error(field, "expected " + std::string(what) + ", got " + Describe(field.node));
    return false;
}

void YamlReader::CheckKeys(const YamlField& map, std::initializer_list<std::string_view> allowed) {
    std::set<std::string> seen;
    for (auto it = map.node.begin(); it != map.node.end(); ++it) {
        const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
        const std::string path = map.path.empty() ? key : map.path + "." + key;
        bool known = false;
        for (const auto& a : allowed) known = known || key == a;
        if (!known) {
            Error(it->first.Mark(), path,
                  "unknown key '" + key + "' (allowed here: " + JoinWords(allowed) + ")");
        } else if (!seen.insert(key).second) {
            Error(it->first.Mark(), path, "key '" + key + "' is given twice");
        }
    }
}

std::optional<YamlField> YamlReader::Optional(const YamlField& map, std::string_view key) const {
    if (!map.node.IsMap()) return std::nullopt;
    for (auto it = map.node.begin(); it != map.node.end(); ++it) {
        if (!it->first.IsScalar() || it->first.Scalar() != key) continue;
        const std::string path =
            map.path.empty() ? std::string(key) : map.path + "." + std::string(key);
        return YamlField{it->second, path, ValueMark(it->second, it->first.Mark())};
    }
    return std::nullopt;
}

std::optional<YamlField> YamlReader::Required(const YamlField& map, std::string_view key,
                                              std::string_view expected) {
    auto field = Optional(map, key);
    if (!field) {
        const std::string path =
            map.path.empty() ? std::string(key) : map.path + "." + std::string(key);
        Error(map.mark, path,
              "missing required key '" + std::string(key) + "' (expected " + std::string(expected) +
                  ")");
    }
    return field;
}

YamlField YamlReader::Element(const YamlField& sequence, std::size_t i) const {
    const YAML::Node node = sequence.node[i];
    return YamlField{node, sequence.path + "[" + std::to_string(i) + "]",
                     ValueMark(node, sequence.mark)};
}

std::optional<double> YamlReader::Number(const YamlField& field, std::string_view expected) {
    double value = 0.0;
    if (!field.node.IsScalar() || !YAML::convert<double>::decode(field.node, value) ||
        !std::isfinite(value)) {
        Error(field, "expected " + std::string(expected) + ", got " + Describe(field.node));
        return std::nullopt;
    }
    return value;
}

std::optional<double> YamlReader::Positive(const YamlField& field, std::string_view unit) {
    const std::string expected = "a positive number" + Unit(unit);
    const auto value = Number(field, expected);
    if (value && *value <= 0.0) {
        Error(field, "expected " + expected + ", got " + Describe(field.node) +
                         (*value == 0.0 ? " (zero)" : " (negative)"));
        return std::nullopt;
    }
    return value;
}

std::optional<double> YamlReader::NonNegative(const YamlField& field, std::string_view unit) {
    const std::string expected = "a number >= 0" + Unit(unit);
    const auto value = Number(field, expected);
    if (value && *value < 0.0) {
        Error(field, "expected " + expected + ", got " + Describe(field.node));
        return std::nullopt;
    }
    return value;
}

std::optional<double> YamlReader::InRange(const YamlField& field, double lo, double hi,
                                          std::string_view unit) {
    std::ostringstream expected;
    expected << "a number in [" << lo << ", " << hi << "]" << Unit(unit);
    const auto value = Number(field, expected.str());
    if (value && (*value < lo || *value > hi)) {
        Error(field, "expected " + expected.str() + ", got " + Describe(field.node));
        return std::nullopt;
    }
    return value;
}

std::optional<long long> YamlReader::Integer(const YamlField& field, std::string_view expected) {
    long long value = 0;
    if (!field.node.IsScalar() || !YAML::convert<long long>::decode(field.node, value)) {
        Error(field, "expected " + std::string(expected) + ", got " + Describe(field.node));
        return std::nullopt;
    }
    return value;
}

std::optional<bool> YamlReader::Bool(const YamlField& field) {
    bool value = false;
    if (!field.node.IsScalar() || !YAML::convert<bool>::decode(field.node, value)) {
        Error(field, "expected true or false, got " + Describe(field.node));
        return std::nullopt;
    }
    return value;
}

std::optional<std::string> YamlReader::String(const YamlField& field, std::string_view expected) {
    if (!field.node.IsScalar() || field.node.Scalar().empty()) {
        Error(field, "expected " + std::string(expected) + ", got " + Describe(field.node));
        return std::nullopt;
    }
    return field.node.Scalar();
}

std::optional<std::string> YamlReader::Choice(const YamlField& field,
                                              std::initializer_list<std::string_view> choices) {
    const std::string expected = "one of: " + JoinWords(choices);
    auto value = String(field, expected);
    if (!value) return std::nullopt;
    for (const auto& c : choices) {
        if (*value == c) return value;
    }
    Error(field, "expected " + expected + ", got " + Describe(field.node));
    return std::nullopt;
}

std::optional<std::vector<double>> YamlReader::Numbers(const YamlField& field, std::size_t n,
                                                       std::string_view expected) {
    if (!field.node.IsSequence() || field.node.size() != n) {
        Error(field, "expected " + std::string(expected) + " (" + std::to_string(n) +
                         " numbers), got " +
                         (field.node.IsSequence() ? std::to_string(field.node.size()) + " values"
                                                  : Describe(field.node)));
        return std::nullopt;
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < n; ++i) {
        const auto v = Number(Element(field, i), "a number");
        if (!v) return std::nullopt;
        values.push_back(*v);
    }
    return values;
}

std::optional<std::vector<Eigen::Vector2d>> YamlReader::Points2(const YamlField& field,
                                                                std::size_t min_count) {
    const std::string expected =
        "a sequence of at least " + std::to_string(min_count) + " points [[x, y], ...] in m";
    if (!field.node.IsSequence() || field.node.size() < min_count) {
        Error(field, "expected " + expected + ", got " +
                         (field.node.IsSequence() ? std::to_string(field.node.size()) + " points"
                                                  : Describe(field.node)));
        return std::nullopt;
    }
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i < field.node.size(); ++i) {
        const auto xy = Numbers(Element(field, i), 2, "a point [x, y] in m");
        if (!xy) return std::nullopt;
        points.emplace_back((*xy)[0], (*xy)[1]);
    }
    return points;
}

}  // namespace ariadne::world
