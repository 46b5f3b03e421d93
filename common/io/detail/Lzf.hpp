#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace ariadne::io::detail {

/// Decompresses LZF data (the codec of PCD's binary_compressed) into exactly `expected_size`
/// bytes; false when the stream is malformed or does not produce that many bytes.
bool LzfDecompress(std::string_view in, std::size_t expected_size, std::vector<unsigned char>& out);

}  // namespace ariadne::io::detail
