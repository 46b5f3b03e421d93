#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>

/// Internal: scalar field types of binary point formats (PLY, PCD) and their decoding.
namespace ariadne::io::detail {

enum class ScalarType : std::uint8_t {
    kInt8,
    kUInt8,
    kInt16,
    kUInt16,
    kInt32,
    kUInt32,
    kFloat32,
    kFloat64
};

/// Size in bytes of one value.
std::size_t ScalarSize(ScalarType type);

/// Largest value of an unsigned integer type (for intensity scaling), 0 for the others.
double UnsignedMax(ScalarType type);

/// PLY type names (char, uchar, ..., float32, double, ...).
std::optional<ScalarType> PlyScalarType(std::string_view name);

/// PCD TYPE letter (I, U, F) and SIZE in bytes.
std::optional<ScalarType> PcdScalarType(char type, std::size_t size);

/// Decodes one value at `data` (no alignment needed); swaps bytes when `big_endian` differs
/// from the host.
double DecodeScalar(const unsigned char* data, ScalarType type, bool big_endian);

}  // namespace ariadne::io::detail
