#include "harness/plugin/PluginRegistry.h"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;

PluginRegistry::PluginRegistry(const std::vector<fs::path>& folders) : folders_(folders) {
    std::set<std::string> names;
    for (const auto& folder : folders) {
        std::error_code ec;
        if (!fs::is_directory(folder, ec)) continue;
        std::vector<fs::path> files;
        for (const auto& entry : fs::directory_iterator(folder, ec)) {
            const std::string file = entry.path().filename().string();
            if (entry.is_regular_file() && file.rfind("lib", 0) == 0 &&
                entry.path().extension() == ".so")
                files.push_back(entry.path());
        }
        std::sort(files.begin(), files.end());
        for (const auto& file : files) {
            try {
                auto plugin = Plugin::Load(file);
                if (names.insert(plugin->Name()).second) plugins_.push_back(std::move(plugin));
            } catch (const Error& e) {
                load_errors_.push_back(e.what());
            }
        }
    }
}

std::shared_ptr<const Plugin> PluginRegistry::Find(const std::string& name_or_path,
                                                   const fs::path& relative_to) const {
    if (name_or_path.find('/') != std::string::npos ||
        fs::path(name_or_path).extension() == ".so") {
        const fs::path path(name_or_path);
        return Plugin::Load(path.is_absolute() || relative_to.empty()
                                ? path
                                : (relative_to / path).lexically_normal());
    }
    for (const auto& plugin : plugins_)
        if (plugin->Name() == name_or_path) return plugin;
    std::ostringstream message;
    message << "no plugin named '" << name_or_path << "'; found:";
    for (const auto& plugin : plugins_) message << " " << plugin->Name();
    if (plugins_.empty()) message << " none";
    message << " (searched:";
    for (const auto& folder : folders_) message << " " << folder.string();
    message << ")";
    for (const auto& error : load_errors_) message << "; not loaded: " << error;
    throw Error(message.str());
}

std::vector<fs::path> DefaultPluginFolders() {
    std::vector<fs::path> folders;
    if (const char* env = std::getenv("RGBDBENCH_PLUGIN_PATH")) {
        std::stringstream list(env);
        std::string item;
        while (std::getline(list, item, ':'))
            if (!item.empty()) folders.emplace_back(item);
    }
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        folders.push_back(exe.parent_path() / "plugins");
        folders.push_back(exe.parent_path().parent_path() / "lib" / "rgbdbench" / "plugins");
    }
    return folders;
}

}  // namespace rgbdbench::harness
