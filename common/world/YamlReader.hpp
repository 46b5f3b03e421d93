#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ariadne::world {

/// One problem found in a YAML file: where it is (1-based line and column, 0 when unknown),
/// which key (`objects[3].table.size`) and what was expected.
struct YamlError {
    std::string file;      ///< the file as the caller named it
    int line = 0;          ///< 1-based line, 0 when the problem concerns the whole file
    int column = 0;        ///< 1-based column
    std::string key_path;  ///< key path from the document root, empty for the root
    std::string message;   ///< what is wrong and what was expected

    /// "file:line:column: key_path: message" (line/column or key path left out when unknown).
    std::string ToString() const;
};

/// A YAML node together with its key path and the position to report for it.
struct YamlField {
    YAML::Node node;   ///< the value (may be null)
    std::string path;  ///< e.g. "objects[3].table.size"
    YAML::Mark mark;   ///< where the value starts (the key's position for empty values)
};

/// Typed, reporting access to a YAML document. Every failed read appends one YamlError and
/// returns nullopt, so a loader can collect all problems of a file in one pass. Never throws.
class YamlReader {
  public:
    /// `file` is used in messages only; `errors` receives the problems and must outlive the reader.
    YamlReader(std::string file, std::vector<YamlError>* errors);

    /// Parses text; reports a syntax error with its position and returns nullopt.
    std::optional<YamlField> Parse(const std::string& text);

    /// Appends an error at the field.
    void Error(const YamlField& field, const std::string& message);
    /// Appends an error at a mark with a key path.
    void Error(const YAML::Mark& mark, const std::string& path, const std::string& message);

    /// True when the field is a map; otherwise reports "expected <what>".
    bool ExpectMap(const YamlField& field, std::string_view what);
    /// True when the field is a sequence; otherwise reports "expected <what>".
    bool ExpectSequence(const YamlField& field, std::string_view what);
    /// Reports every key of a map that is not in `allowed`, and every key given twice.
    void CheckKeys(const YamlField& map, std::initializer_list<std::string_view> allowed);

    /// The value of `key` in a map, or nullopt (and an error naming what is expected) when absent.
    std::optional<YamlField> Required(const YamlField& map, std::string_view key,
                                      std::string_view expected);
    /// The value of `key` in a map, or nullopt without an error when absent.
    std::optional<YamlField> Optional(const YamlField& map, std::string_view key) const;
    /// The i-th element of a sequence.
    YamlField Element(const YamlField& sequence, std::size_t i) const;

    /// A finite number; `expected` describes it in the message ("a number in metres").
    std::optional<double> Number(const YamlField& field, std::string_view expected);
    /// A finite number > 0.
    std::optional<double> Positive(const YamlField& field, std::string_view unit);
    /// A finite number >= 0.
    std::optional<double> NonNegative(const YamlField& field, std::string_view unit);
    /// A finite number in [lo, hi].
    std::optional<double> InRange(const YamlField& field, double lo, double hi,
                                  std::string_view unit);
    /// An integer (no fraction).
    std::optional<long long> Integer(const YamlField& field, std::string_view expected);
    /// true / false.
    std::optional<bool> Bool(const YamlField& field);
    /// A non-empty scalar string.
    std::optional<std::string> String(const YamlField& field, std::string_view expected);
    /// One of the given words.
    std::optional<std::string> Choice(const YamlField& field,
                                      std::initializer_list<std::string_view> choices);
    /// A sequence of exactly n finite numbers; `expected` describes it ("[x, y, yaw] in m and
    /// deg").
    std::optional<std::vector<double>> Numbers(const YamlField& field, std::size_t n,
                                               std::string_view expected);
    /// A sequence of at least `min_count` 2D points [[x, y], ...].
    std::optional<std::vector<Eigen::Vector2d>> Points2(const YamlField& field,
                                                        std::size_t min_count);

    const std::string& file() const { return file_; }

  private:
    std::string file_;
    std::vector<YamlError>* errors_;
};

/// Short text for a node's content in messages: the scalar itself, or "a map" / "a sequence".
std::string Describe(const YAML::Node& node);

}  // namespace ariadne::world
