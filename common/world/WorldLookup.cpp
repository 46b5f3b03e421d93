#include "world/WorldLookup.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <system_error>

#ifndef ARIADNE_WORLDS_SOURCE_DIR
#define ARIADNE_WORLDS_SOURCE_DIR ""
#endif

namespace ariadne::world {
namespace {

namespace fs = std::filesystem;

bool IsDir(const fs::path& p) {
    std::error_code ec;
    return !p.empty() && fs::is_directory(p, ec);
}

bool LooksLikePath(const std::string& s) {
    const fs::path p(s);
    return s.find('/') != std::string::npos || p.extension() == ".yaml" || p.extension() == ".yml";
}

}  // namespace

std::vector<fs::path> DefaultWorldDirs() {
    std::vector<fs::path> dirs;
    if (const char* env = std::getenv("ARIADNE_WORLDS_DIR")) {
        std::stringstream list(env);
        for (std::string dir; std::getline(list, dir, ':');) {
            if (IsDir(dir)) dirs.emplace_back(dir);
        }
    }
    if (IsDir(ARIADNE_WORLDS_SOURCE_DIR)) dirs.emplace_back(ARIADNE_WORLDS_SOURCE_DIR);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path() / ".." / "share" / "ariadne" / "worlds";
        if (IsDir(installed)) dirs.push_back(fs::weakly_canonical(installed, ec));
    }
    return dirs;
}

std::vector<std::string> ListWorlds(const std::vector<fs::path>& dirs) {
    std::vector<std::string> names;
    for (const auto& dir : dirs) {
        std::error_code ec;
        for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
            if (it->path().extension() == ".yaml" && it->is_regular_file(ec)) {
                names.push_back(it->path().stem().string());
            }
        }
    }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return names;
}

WorldLocation FindWorld(const std::string& name_or_path, const std::vector<fs::path>& dirs) {
    WorldLocation location;
    std::error_code ec;
    if (LooksLikePath(name_or_path)) {
        if (fs::is_regular_file(name_or_path, ec)) {
            location.file = name_or_path;
        } else {
            location.error = "world file '" + name_or_path + "' does not exist";
        }
        return location;
    }
    for (const auto& dir : dirs) {
        const fs::path candidate = dir / (name_or_path + ".yaml");
        if (fs::is_regular_file(candidate, ec)) {
            location.file = candidate;
            return location;
        }
    }
    std::string available, searched;
    for (const auto& name : ListWorlds(dirs)) available += (available.empty() ? "" : ", ") + name;
    for (const auto& dir : dirs) searched += (searched.empty() ? "" : ", ") + dir.string();
    location.error =
        "unknown world '" + name_or_path +
        "'; available worlds: " + (available.empty() ? "none" : available) +
        " (searched: " + (searched.empty() ? "no folder; set ARIADNE_WORLDS_DIR" : searched) + ")";
    return location;
}

}  // namespace ariadne::world
