// Test helpers that drive a plugin through its C table alone: the library opened with dlopen and
// one tracker instance. Deliberately independent of the harness's own loader.
#pragma once

#include <rgbdbench/plugin_abi.h>

#include <string>

namespace rgbdbench::tests {

// A plugin library opened with dlopen (RTLD_NOW | RTLD_LOCAL) and closed on destruction.
class PluginLibrary {
public:
    // Throws std::runtime_error with dlerror()'s message when the library or its entry symbol
    // cannot be found.
    explicit PluginLibrary(const std::string& path);
    ~PluginLibrary();
    PluginLibrary(const PluginLibrary&) = delete;
    PluginLibrary& operator=(const PluginLibrary&) = delete;

    // The table returned by rgbdbench_plugin_entry (never null: checked on opening).
    const RgbdbenchPlugin& Table() const { return *table_; }
    // The tracker type called name, or nullptr.
    const RgbdbenchTrackerType* FindType(const std::string& name) const;

private:
    void* handle_ = nullptr;
    const RgbdbenchPlugin* table_ = nullptr;
};

// One instance of a tracker type; destroy()ed on destruction.
class TrackerInstance {
public:
    // Calls create(); when it fails, Created() is false and CreateError() holds its message.
    TrackerInstance(const RgbdbenchPlugin& plugin, const std::string& type,
                    const std::string& parameters_json);
    ~TrackerInstance();
    TrackerInstance(const TrackerInstance&) = delete;
    TrackerInstance& operator=(const TrackerInstance&) = delete;

    bool Created() const { return instance_ != nullptr; }
    const std::string& CreateError() const { return create_error_; }
    RgbdbenchStatus CreateStatus() const { return create_status_; }

    RgbdbenchStatus Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box);
    RgbdbenchStatus Update(const RgbdbenchFrame& frame, RgbdbenchResult& result);
    std::string LastError() const;

private:
    const RgbdbenchPlugin& plugin_;
    RgbdbenchInstance* instance_ = nullptr;
    std::string create_error_;
    RgbdbenchStatus create_status_ = RGBDBENCH_ERROR;
};

}  // namespace rgbdbench::tests
