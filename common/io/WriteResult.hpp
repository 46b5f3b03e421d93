#pragma once

#include <string>

namespace ariadne::io {

/// The outcome of writing a file: `error` is empty on success, otherwise "path: what went wrong".
struct WriteResult {
    std::string error;

    bool ok() const { return error.empty(); }
};

}  // namespace ariadne::io
