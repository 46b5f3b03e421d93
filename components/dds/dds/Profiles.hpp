#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ariadne::dds {

/// The profiles one XML file declares (profile_name attributes), for checks and messages.
struct ProfilesSummary {
    std::filesystem::path file;
    std::vector<std::string> participants;
    std::vector<std::string> data_writers;
    std::vector<std::string> data_readers;
};

/// The profiles file used when none is given: $ARIADNE_DDS_PROFILES_FILE, else
/// <executable dir>/../share/ariadne/dds/ariadne_profiles.xml (build tree and installation alike).
std::filesystem::path DefaultProfilesFile();

/// Parses `file` (reporting malformed XML with file and line), lists its profiles and loads it
/// into Fast DDS once per process. Throws std::runtime_error with a clear message on any failure.
ProfilesSummary LoadProfiles(const std::filesystem::path& file);

/// Only the parsing and listing step of LoadProfiles (no Fast DDS involved). Throws likewise.
ProfilesSummary ReadProfilesSummary(const std::filesystem::path& file);

/// Joins names for messages: "a, b, c" (or "none").
std::string JoinNames(const std::vector<std::string>& names);

}  // namespace ariadne::dds
