#include "io/UosDirectory.hpp"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace ariadne::io {
namespace {

// The NNN of "scanNNN.3d", or -1 when the name does not have that form.
int ScanNumber(const std::string& name) {
    constexpr std::string_view kPrefix = "scan";
    constexpr std::string_view kSuffix = ".3d";
    if (name.size() <= kPrefix.size() + kSuffix.size() || !name.starts_with(kPrefix) ||
        !name.ends_with(kSuffix)) {
        return -1;
    }
    const std::string digits =
        name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
    if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(),
                                          [](unsigned char c) { return std::isdigit(c) != 0; })) {
        return -1;
    }
    return std::stoi(digits);
}

}  // namespace

UosDirectoryListing ListUosDirectory(const std::filesystem::path& dir) {
    UosDirectoryListing listing;
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        listing.error = dir.string() + ": no such folder";
        return listing;
    }
    for (const auto& item : std::filesystem::directory_iterator(dir, ec)) {
        const int number = ScanNumber(item.path().filename().string());
        if (number < 0 || !item.is_regular_file(ec)) continue;
        std::filesystem::path pose = item.path();
        pose.replace_extension(".pose");
        listing.scans.push_back({number, item.path(), pose});
    }
    if (ec) {
        listing.error = dir.string() + ": cannot list the folder: " + ec.message();
        return listing;
    }
    std::sort(listing.scans.begin(), listing.scans.end(),
              [](const auto& a, const auto& b) { return a.index < b.index; });
    for (std::size_t k = 0; k < listing.scans.size(); ++k) {
        const UosDirectoryEntry& e = listing.scans[k];
        if (k > 0 && listing.scans[k - 1].index == e.index) {
            listing.error = dir.string() + ": " +
                            listing.scans[k - 1].scan_path.filename().string() + " and " +
                            e.scan_path.filename().string() + " have the same number";
        } else if (!std::filesystem::is_regular_file(e.pose_path, ec)) {
            listing.error = e.pose_path.string() + ": missing (every scanNNN.3d needs its .pose)";
        }
        if (!listing.ok()) {
            listing.scans.clear();
            return listing;
        }
    }
    if (listing.scans.empty()) listing.error = dir.string() + ": no scanNNN.3d files";
    return listing;
}

}  // namespace ariadne::io
