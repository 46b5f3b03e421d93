#include "dds/Profiles.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <map>
#include <mutex>
#include <stdexcept>

#include "dds/FastDdsLog.hpp"
#include "dds/ReturnCode.hpp"

namespace ariadne::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

std::filesystem::path ExecutableDir() {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::current_path() : exe.parent_path();
}

std::string Where(const std::filesystem::path& file, const tinyxml2::XMLElement* e) {
    return file.string() + ":" + std::to_string(e->GetLineNum());
}

void CollectProfiles(const std::filesystem::path& file, const tinyxml2::XMLElement* profiles,
                     ProfilesSummary& summary) {
    static const std::map<std::string, std::vector<std::string> ProfilesSummary::*> kKinds = {
        {"participant", &ProfilesSummary::participants},
        {"data_writer", &ProfilesSummary::data_writers},
        {"data_reader", &ProfilesSummary::data_readers}};
    for (auto* e = profiles->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
        const auto kind = kKinds.find(e->Name());
        if (kind == kKinds.end()) continue;
        const char* name = e->Attribute("profile_name");
        if (name == nullptr || *name == '\0') {
            throw std::runtime_error(Where(file, e) + ": <" + e->Name() +
                                     "> has no profile_name attribute");
        }
        auto& list = summary.*(kind->second);
        if (std::find(list.begin(), list.end(), name) != list.end()) {
            throw std::runtime_error(Where(file, e) + ": duplicate " + e->Name() + " profile '" +
                                     name + "'");
        }
        list.emplace_back(name);
    }
}

}  // namespace

std::filesystem::path DefaultProfilesFile() {
    if (const char* env = std::getenv("ARIADNE_DDS_PROFILES_FILE"); env != nullptr && *env) {
        return env;
    }
    return (ExecutableDir() / ".." / "share" / "ariadne" / "dds" / "ariadne_profiles.xml")
        .lexically_normal();
}

std::string JoinNames(const std::vector<std::string>& names) {
    if (names.empty()) return "none";
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

ProfilesSummary ReadProfilesSummary(const std::filesystem::path& file) {
    if (!std::filesystem::is_regular_file(file)) {
        throw std::runtime_error("DDS profiles file " + file.string() +
                                 " does not exist (set --dds-profiles-file or "
                                 "ARIADNE_DDS_PROFILES_FILE)");
    }
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
        // tinyxml2's text reads "Error=<name> ErrorID=.. Line number=N: <detail>": keep the detail.
        std::string detail = doc.ErrorStr();
        if (const auto at = detail.find(": "); at != std::string::npos)
            detail = detail.substr(at + 2);
        throw std::runtime_error("DDS profiles file " + file.string() + ":" +
                                 std::to_string(doc.ErrorLineNum()) + ": malformed XML (" +
                                 doc.ErrorName() + ": " + detail + ")");
    }
    const tinyxml2::XMLElement* root = doc.RootElement();
    const tinyxml2::XMLElement* profiles = nullptr;
    if (root != nullptr && std::string(root->Name()) == "profiles") profiles = root;
    if (root != nullptr && std::string(root->Name()) == "dds") {
        profiles = root->FirstChildElement("profiles");
    }
    if (profiles == nullptr) {
        throw std::runtime_error("DDS profiles file " + file.string() +
                                 ": expected <dds><profiles>...</profiles></dds>");
    }
    ProfilesSummary summary;
    summary.file = file;
    CollectProfiles(file, profiles, summary);
    return summary;
}

ProfilesSummary LoadProfiles(const std::filesystem::path& file) {
    static std::mutex mutex;
    static std::map<std::filesystem::path, ProfilesSummary> loaded;
    const auto key = std::filesystem::weakly_canonical(file);
    std::lock_guard lock(mutex);
    if (const auto it = loaded.find(key); it != loaded.end()) return it->second;
    ProfilesSummary summary = ReadProfilesSummary(file);
    RouteFastDdsLog();
    (void)TakeFastDdsErrors();  // only this file's errors below
    const ReturnCode rc =
        fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file.string());
    if (rc != ReturnCode::RETCODE_OK) {
        // Fast DDS's first parser error names the element it did not accept.
        const auto errors = TakeFastDdsErrors();
        throw std::runtime_error("DDS profiles file " + file.string() +
                                 " was rejected by Fast DDS's XML parser: " +
                                 (errors.empty() ? ReturnCodeName(rc) : errors.front()));
    }
    loaded.emplace(key, summary);
    return summary;
}

}  // namespace ariadne::dds
