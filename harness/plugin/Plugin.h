// A loaded tracker plugin library: dlopen, the ABI version check, the tracker types it offers.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <rgbdbench/plugin_abi.h>

#include "harness/plugin/ParameterSchema.h"

namespace rgbdbench::harness {

struct TrackerTypeInfo {
    std::string name;
    std::string description;
    std::string default_parameters;  // JSON object text, as the plugin declares it
    // The parameter schema the plugin publishes, checked against default_parameters; empty when
    // it publishes none (has_schema false).
    bool has_schema = false;
    std::vector<ParameterSpec> schema;
    // The entry of key, or nullptr (no schema, or no such key).
    const ParameterSpec* FindParameter(const std::string& key) const;
};

class Plugin {
public:
    // Loads the library and checks its entry symbol, ABI version, table and parameter schemas.
    // Throws Error naming the file (and both ABI versions on a mismatch: a plugin built for
    // ABI version 1 is refused, never run through a compatibility layer).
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
