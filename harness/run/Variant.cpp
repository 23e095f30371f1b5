#include "harness/run/Variant.h"

#include <set>

#include "harness/common/Error.h"
#include "harness/config/JsonReader.h"

namespace rgbdbench::harness {

using nlohmann::json;

std::string SafeFileName(const std::string& name) {
    std::string safe;
    for (char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                        c == '-' || c == '_' || c == '.';
        safe += ok ? c : (c == '=' ? '-' : '_');
    }
    if (safe.empty() || safe[0] == '.') safe = "_" + safe;
    return safe;
}

namespace {

bool SameKind(const json& a, const json& b) {
    if (a.is_number() && b.is_number()) return !(a.is_number_integer() && b.is_number_float());
    return a.type() == b.type();
}

void CheckParameter(const std::string& where, const json& defaults, const std::string& key,
                    const json& value, const std::string& tracker) {
    if (!defaults.contains(key)) {
        std::string known;
        for (const auto& item : defaults.items()) known += (known.empty() ? "" : ", ") + item.key();
        throw Error(where + ": unknown parameter of " + tracker +
                    " (known: " + (known.empty() ? "none" : known) + ")");
    }
    if (!SameKind(defaults.at(key), value))
        throw Error(where + ": expected " + JsonTypeName(defaults.at(key)) + " like the default " +
                    defaults.at(key).dump() + ", found " + JsonTypeName(value));
}

std::string ValueText(const json& value) {
    return value.is_string() ? value.get<std::string>() : value.dump();
}

}  // namespace

std::vector<Variant> ExpandVariants(const ExperimentConfig& config, const PluginRegistry& plugins) {
    const std::string file = config.source.string();
    std::vector<Variant> variants;
    std::set<std::string> names, ids;
    for (const TrackerConfig& tracker : config.trackers) {
        std::shared_ptr<const Plugin> plugin;
        try {
            plugin = plugins.Find(tracker.plugin);
        } catch (const Error& e) {
            throw Error(file + ": " + tracker.json_path + ".plugin: " + e.what());
        }
        const TrackerTypeInfo* type = nullptr;
        try {
            type = &plugin->FindTrackerType(tracker.type);
        } catch (const Error& e) {
            throw Error(file + ": " + tracker.json_path + ".type: " + e.what());
        }
        const json defaults = json::parse(type->default_parameters);
        const std::string label = plugin->Name() + "/" + type->name;
        for (const auto& item : tracker.parameters.items())
            CheckParameter(file + ": " + tracker.json_path + ".parameters." + item.key(), defaults,
                           item.key(), item.value(), label);
        for (const auto& [key, values] : tracker.sweep)
            for (size_t i = 0; i < values.size(); ++i)
                CheckParameter(file + ": " + tracker.json_path + ".sweep." + key + "[" +
                                   std::to_string(i) + "]",
                               defaults, key, values[i], label);

        // Grid over the swept keys (std::map order), odometer style.
        std::vector<size_t> index(tracker.sweep.size(), 0);
        while (true) {
            Variant variant;
            variant.plugin = plugin;
            variant.tracker_type = type->name;
            variant.overrides = tracker.parameters;
            std::string suffix;
            size_t k = 0;
            for (const auto& [key, values] : tracker.sweep) {
                variant.overrides[key] = values[index[k]];
                suffix += (suffix.empty() ? "" : ",") + key + "=" + ValueText(values[index[k]]);
                ++k;
            }
            variant.name = tracker.name + (suffix.empty() ? "" : "[" + suffix + "]");
            variant.id = SafeFileName(variant.name);
            variant.parameters = defaults;
            variant.parameters.update(variant.overrides);
            if (!names.insert(variant.name).second || !ids.insert(variant.id).second)
                throw Error(file + ": " + tracker.json_path + ": a second tracker variant named '" +
                            variant.name + "' (give each tracker entry a distinct \"name\")");
            variants.push_back(std::move(variant));
            // Advance the odometer.
            size_t digit = 0;
            auto it = tracker.sweep.begin();
            for (; digit < index.size(); ++digit, ++it) {
                if (++index[digit] < it->second.size()) break;
                index[digit] = 0;
            }
            if (digit == index.size()) break;
        }
    }
    return variants;
}

}  // namespace rgbdbench::harness
