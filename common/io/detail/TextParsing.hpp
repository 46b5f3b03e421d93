#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/ReadResult.hpp"

/// Internal helpers of the readers: file slurping, line cursors with line numbers, number
/// parsing with std::from_chars, and the filtered cloud builder. Not part of the public API.
namespace ariadne::io::detail {

/// Reads a whole file into `content`; on failure returns false and sets `error` ("path: why").
bool ReadWholeFile(const std::filesystem::path& path, std::string& content, std::string& error);

/// Walks text line by line (LF or CRLF), counting lines from 1.
class LineReader {
  public:
    explicit LineReader(std::string_view text) : text_(text) {}
    /// Next line without its terminator; false at the end of the text.
    bool Next(std::string_view& line);
    /// Number of the line last returned by Next (1-based).
    std::size_t LineNumber() const { return line_number_; }
    /// Byte offset of the first character after the line last returned.
    std::size_t Offset() const { return pos_; }

  private:
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t line_number_ = 0;
};

/// The view without leading and trailing blanks (space, tab, CR).
std::string_view Trim(std::string_view s);

/// Lower-case copy of an ASCII string.
std::string ToLower(std::string_view s);

/// Parses one whole token as a double (accepts a leading '+', "nan", "inf"); false otherwise.
bool ParseDouble(std::string_view token, double& value);

/// Parses one whole token as a non-negative integer; false otherwise.
bool ParseSize(std::string_view token, std::size_t& value);

/// Splits a line into tokens: on runs of blanks when delimiter is 0, otherwise on the delimiter
/// (tokens trimmed). Clears and fills `tokens`.
void SplitTokens(std::string_view line, char delimiter, std::vector<std::string_view>& tokens);

/// The text in single quotes, for messages.
std::string Quoted(std::string_view s);

/// "path:line: message".
std::string AtLine(const std::filesystem::path& path, std::size_t line, const std::string& message);

/// "path: message".
std::string InFile(const std::filesystem::path& path, const std::string& message);

/// Collects points while applying ReaderConfig's filters and counting what they drop.
class CloudBuilder {
  public:
    CloudBuilder(const ReaderConfig& config, CloudReadResult& result, bool with_intensity);
    void Reserve(std::size_t n);
    /// Adds one point (metres) with its raw intensity (ignored when built without intensity).
    void Add(const Eigen::Vector3d& p, double intensity = 0.0);
    /// Scales raw intensity into reflectance 0..1 by `type_max` when > 0, else by the observed
    /// maximum when it exceeds 1, and records the factor.
    void Finish(double type_max = 0.0);

  private:
    const ReaderConfig& config_;
    CloudReadResult& result_;
    bool with_intensity_;
    std::vector<double> raw_intensity_;
};

}  // namespace ariadne::io::detail
