// A loaded tracker plugin library: dlopen, the ABI version check, the tracker types it offers.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <rgbdbench/plugin_abi.h>

namespace rgbdbench::harness {

struct TrackerTypeInfo {
    std::string name;
    std::string description;
    std::string default_parameters;  // JSON object text, as the plugin declares it
};

class Plugin {
public:
    // Loads the library and checks its entry symbol and ABI version. Throws Error naming the file
    // (and both ABI versions on a mismatch).
    static std::shared_ptr<const Plugin> Load(const std::filesystem::path& path);
    ~Plugin();
    Plugin(const Plugin&) = delete;
    Plugin& operator=(const Plugin&) = delete;

    const std::string& Name() const { return name_; }
    const std::string& Version() const { return version_; }
    const std::filesystem::path& Path() const { return path_; }
    // Hash of the library file: results computed by another build are never reused.
    const std::string& BinaryHash() const { return binary_hash_; }
    const std::vector<TrackerTypeInfo>& TrackerTypes() const { return types_; }
    // Throws Error listing the offered types when there is no such type.
    const TrackerTypeInfo& FindTrackerType(const std::string& type) const;
    const RgbdbenchPlugin& Table() const { return *table_; }

private:
    Plugin() = default;
    void* handle_ = nullptr;
    const RgbdbenchPlugin* table_ = nullptr;
    std::filesystem::path path_;
    std::string name_, version_, binary_hash_;
    std::vector<TrackerTypeInfo> types_;
};

}  // namespace rgbdbench::harness
