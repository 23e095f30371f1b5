#include "PluginLibrary.h"

#include <dlfcn.h>

#include <stdexcept>

namespace rgbdbench::tests {

PluginLibrary::PluginLibrary(const std::string& path) {
    handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle_ == nullptr) throw std::runtime_error("dlopen " + path + ": " + dlerror());
    void* symbol = dlsym(handle_, RGBDBENCH_PLUGIN_ENTRY_NAME);
    if (symbol == nullptr) {
        const std::string why = dlerror();
        dlclose(handle_);
        throw std::runtime_error("dlsym " + path + ": " + why);
    }
    // POSIX guarantees that a function pointer survives the trip through void*.
    const auto entry = reinterpret_cast<RgbdbenchPluginEntry>(symbol);
    table_ = entry();
    if (table_ == nullptr) {
        dlclose(handle_);
        throw std::runtime_error(path + ": " RGBDBENCH_PLUGIN_ENTRY_NAME " returned null");
    }
}

PluginLibrary::~PluginLibrary() { dlclose(handle_); }

const RgbdbenchTrackerType* PluginLibrary::FindType(const std::string& name) const {
    for (int i = 0; i < table_->tracker_type_count; ++i)
        if (name == table_->tracker_types[i].name) return &table_->tracker_types[i];
    return nullptr;
}

TrackerInstance::TrackerInstance(const RgbdbenchPlugin& plugin, const std::string& type,
                                 const std::string& parameters_json)
    : plugin_(plugin) {
    char error[1024] = "(create left the error buffer untouched)";
    create_status_ =
        plugin_.create(type.c_str(), parameters_json.c_str(), &instance_, error, sizeof(error));
    if (instance_ == nullptr) create_error_ = error;
}

TrackerInstance::~TrackerInstance() { plugin_.destroy(instance_); }

RgbdbenchStatus TrackerInstance::Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) {
    return plugin_.init(instance_, &frame, box);
}

RgbdbenchStatus TrackerInstance::Update(const RgbdbenchFrame& frame, RgbdbenchResult& result) {
    return plugin_.update(instance_, &frame, &result);
}

std::string TrackerInstance::LastError() const { return plugin_.last_error(instance_); }

}  // namespace rgbdbench::tests
