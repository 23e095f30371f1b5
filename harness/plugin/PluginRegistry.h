// The plugins the harness knows about, found in plugin folders. Created in main and passed down
// (no global registry).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "harness/plugin/Plugin.h"

namespace rgbdbench::harness {

class PluginRegistry {
public:
    // Loads every lib*.so in the folders (in order; a name seen twice keeps the first). A library
    // that fails to load does not stop the others: its message is kept in LoadErrors().
    explicit PluginRegistry(const std::vector<std::filesystem::path>& folders);

    // By declared plugin name, or by a path to a library file (anything holding a '/' or ending
    // in ".so"); a relative path is resolved against `relative_to` when given (a config's
    // folder), else against the current folder. Throws Error listing the known plugins (and any
    // load errors) when not found.
    std::shared_ptr<const Plugin> Find(const std::string& name_or_path,
                                       const std::filesystem::path& relative_to = {}) const;

    const std::vector<std::shared_ptr<const Plugin>>& Plugins() const { return plugins_; }
    const std::vector<std::string>& LoadErrors() const { return load_errors_; }
    const std::vector<std::filesystem::path>& Folders() const { return folders_; }

private:
    std::vector<std::filesystem::path> folders_;
    std::vector<std::shared_ptr<const Plugin>> plugins_;
    std::vector<std::string> load_errors_;
};

// The default search path: $RGBDBENCH_PLUGIN_PATH (colon-separated), then plugins/ beside the
// running executable, then ../lib/rgbdbench/plugins relative to it (installed layout).
std::vector<std::filesystem::path> DefaultPluginFolders();

}  // namespace rgbdbench::harness
