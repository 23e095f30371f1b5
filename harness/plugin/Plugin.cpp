#include "harness/plugin/Plugin.h"

#include <dlfcn.h>

#include <nlohmann/json.hpp>

#include "harness/common/Error.h"
#include "harness/common/Hash.h"

namespace rgbdbench::harness {

std::shared_ptr<const Plugin> Plugin::Load(const std::filesystem::path& path) {
    const std::string where = path.string();
    if (!std::filesystem::is_regular_file(path)) throw Error(where + ": plugin file not found");
    std::shared_ptr<Plugin> plugin(new Plugin());
    plugin->path_ = path;
    plugin->handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (plugin->handle_ == nullptr) {
        const char* why = dlerror();
        throw Error(where + ": cannot load plugin: " + (why ? why : "unknown dlopen error"));
    }
    dlerror();
    void* symbol = dlsym(plugin->handle_, RGBDBENCH_PLUGIN_ENTRY_NAME);
    if (symbol == nullptr)
        throw Error(where + ": not an rgbdbench plugin (no exported '" RGBDBENCH_PLUGIN_ENTRY_NAME
                            "' function)");
    const auto entry = reinterpret_cast<RgbdbenchPluginEntry>(symbol);
    const RgbdbenchPlugin* table = entry();
    if (table == nullptr) throw Error(where + ": " RGBDBENCH_PLUGIN_ENTRY_NAME "() returned NULL");
    // The version is the only field whose position every ABI version shares: read it first.
    if (table->abi_version != RGBDBENCH_ABI_VERSION)
        throw Error(where + ": plugin built against rgbdbench plugin ABI version " +
                    std::to_string(table->abi_version) + ", this harness speaks version " +
                    std::to_string(RGBDBENCH_ABI_VERSION) +
                    "; rebuild the plugin against the current rgbdbench headers");
    // Within version 2 the table may only have grown: the base layout must be all there.
    if (table->struct_size < sizeof(RgbdbenchPlugin) ||
        table->tracker_type_size < sizeof(RgbdbenchTrackerType))
        throw Error(where + ": plugin table is smaller than ABI version 2 defines (struct_size " +
                    std::to_string(table->struct_size) + ", tracker_type_size " +
                    std::to_string(table->tracker_type_size) + "; expected at least " +
                    std::to_string(sizeof(RgbdbenchPlugin)) + " and " +
                    std::to_string(sizeof(RgbdbenchTrackerType)) + ")");
    if (!table->plugin_name || !*table->plugin_name || !table->create || !table->init ||
        !table->update || !table->destroy || !table->last_error || table->tracker_type_count < 1 ||
        !table->tracker_types)
        throw Error(where + ": plugin table incomplete (name, functions or tracker types missing)");
    plugin->table_ = table;
    plugin->name_ = table->plugin_name;
    plugin->version_ = table->plugin_version ? table->plugin_version : "";
    for (int i = 0; i < table->tracker_type_count; ++i) {
        // The plugin's own stride: a later header may have appended fields to the struct.
        const auto& type = *reinterpret_cast<const RgbdbenchTrackerType*>(
            reinterpret_cast<const char*>(table->tracker_types) +
            static_cast<size_t>(i) * table->tracker_type_size);
        if (!type.name || !*type.name)
            throw Error(where + ": tracker type " + std::to_string(i) + " has no name");
        TrackerTypeInfo info;
        info.name = type.name;
        info.description = type.description ? type.description : "";
        info.default_parameters = type.default_parameters ? type.default_parameters : "{}";
        const nlohmann::json defaults =
            nlohmann::json::parse(info.default_parameters, nullptr, false);
        if (defaults.is_discarded() || !defaults.is_object())
            throw Error(where + ": default parameters of tracker type '" + info.name +
                        "' are not a JSON object");
        if (type.parameter_schema != nullptr) {
            try {
                info.schema = ParseParameterSchema(type.parameter_schema, defaults);
            } catch (const Error& e) {
                throw Error(where + ": tracker type '" + info.name + "': " + e.what());
            }
            info.has_schema = true;
        }
        plugin->types_.push_back(std::move(info));
    }
    plugin->binary_hash_ = HashFile(path);
    return plugin;
}

Plugin::~Plugin() {
    if (handle_ != nullptr) dlclose(handle_);
}

const ParameterSpec* TrackerTypeInfo::FindParameter(const std::string& key) const {
    for (const ParameterSpec& spec : schema)
        if (spec.key == key) return &spec;
    return nullptr;
}

const TrackerTypeInfo& Plugin::FindTrackerType(const std::string& type) const {
    std::string offered;
    for (const auto& info : types_) {
        if (info.name == type) return info;
        offered += (offered.empty() ? "" : ", ") + info.name;
    }
    throw Error("plugin '" + name_ + "' (" + path_.string() + ") has no tracker type '" + type +
                "'; it offers: " + offered);
}

}  // namespace rgbdbench::harness
