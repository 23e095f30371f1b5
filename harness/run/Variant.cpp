#include "harness/run/Variant.h"

#include <cstdint>
#include <map>
#include <set>

#include "harness/common/Error.h"
#include "harness/common/JsonReader.h"

namespace rgbdbench::harness {

using nlohmann::json;

std::string SafeFileName(const std::string& name) {
    std::string safe;
    for (char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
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
                    const json& value, const std::string& tracker, const TrackerTypeInfo& type) {
    if (!defaults.contains(key)) {
        std::string known;
        for (const auto& item : defaults.items()) known += (known.empty() ? "" : ", ") + item.key();
        throw Error(where + ": unknown parameter of " + tracker +
                    " (known: " + (known.empty() ? "none" : known) + ")");
    }
    if (!SameKind(defaults.at(key), value))
        throw Error(where + ": expected " + JsonTypeName(defaults.at(key)) + " like the default " +
                    defaults.at(key).dump() + ", found " + JsonTypeName(value));
    if (const ParameterSpec* spec = type.FindParameter(key))
        if (const std::string problem = ParameterProblem(*spec, value); !problem.empty())
            throw Error(where + ": " + problem + " (" + tracker + ": " + spec->description + ")");
    // Integer parameters are 32-bit in the plugins (C++ int, OpenCV's FileStorage): a larger
    // value would wrap inside the plugin, or fail every job, rather than be refused here.
    if (defaults.at(key).is_number_integer() && value.is_number_integer()) {
        const bool fits = value.is_number_unsigned()
                              ? value.get<std::uint64_t>() <= std::uint64_t{2147483647}
                              : value.get<std::int64_t>() >= -2147483648LL &&
                                    value.get<std::int64_t>() <= 2147483647LL;
        if (!fits)
            throw Error(
                where + ": " + value.dump() +
                " is outside the range of an integer parameter (-2147483648 to 2147483647)");
    }
}

std::string ValueText(const json& value) {
    return value.is_string() ? value.get<std::string>() : value.dump();
}

std::string SubstitutePlaceholders(const std::string& text, const std::string& key,
                                   const std::map<std::string, std::string>& values) {
    std::string out;
    for (size_t i = 0; i < text.size();) {
        if (text[i] != '{') {
            out += text[i++];
            continue;
        }
        const size_t close = text.find('}', i);
        const std::string name =
            close == std::string::npos ? "" : text.substr(i + 1, close - i - 1);
        const auto found = values.find(name);
        if (found == values.end())
            throw Error(
                "parameter '" + key + "': \"" + text + "\" holds '" +
                text.substr(i, close == std::string::npos ? std::string::npos : close - i + 1) +
                "'; the placeholders are {variant}, {dataset} and {sequence}");
        out += found->second;
        i = close + 1;
    }
    return out;
}

}  // namespace

json JobParameters(const Variant& variant, const std::string& dataset,
                   const std::string& sequence) {
    const std::map<std::string, std::string> values{
        {"variant", variant.id}, {"dataset", dataset}, {"sequence", sequence}};
    json parameters = variant.parameters;
    for (auto& item : parameters.items())
        if (item.value().is_string() &&
            item.value().get<std::string>().find('{') != std::string::npos)
            item.value() =
                SubstitutePlaceholders(item.value().get<std::string>(), item.key(), values);
    return parameters;
}

std::vector<Variant> ExpandVariants(const ExperimentConfig& config, const PluginRegistry& plugins) {
    const std::string file = config.source.string();
    // A plugin given by path is found relative to the config file, like every path in it.
    const std::filesystem::path base =
        config.source.has_parent_path() ? config.source.parent_path() : std::filesystem::path(".");
    std::vector<Variant> variants;
    std::set<std::string> names, ids;
    for (const TrackerConfig& tracker : config.trackers) {
        std::shared_ptr<const Plugin> plugin;
        try {
            plugin = plugins.Find(tracker.plugin, base);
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
                           item.key(), item.value(), label, *type);
        for (const auto& [key, values] : tracker.sweep)
            for (size_t i = 0; i < values.size(); ++i)
                CheckParameter(file + ": " + tracker.json_path + ".sweep." + key + "[" +
                                   std::to_string(i) + "]",
                               defaults, key, values[i], label, *type);

        auto add = [&](Variant variant) {
            if (variant.name.size() > kMaxNameLength)
                throw Error(file + ": " + tracker.json_path + ": the variant name '" +
                            variant.name.substr(0, 60) + "...' is " +
                            std::to_string(variant.name.size()) +
                            " characters long; it becomes a folder name and may have at most " +
                            std::to_string(kMaxNameLength) +
                            " (shorten the entry's \"name\", or name the points of a list sweep)");
            variant.id = SafeFileName(variant.name);
            variant.parameters = defaults;
            variant.parameters.update(variant.overrides);
            // A misspelt placeholder is the config's mistake: say so now, with its JSON path,
            // rather than when the first job of the variant is planned.
            for (const auto& item : variant.overrides.items()) {
                if (!item.value().is_string()) continue;
                try {
                    SubstitutePlaceholders(item.value().get<std::string>(), item.key(),
                                           {{"variant", ""}, {"dataset", ""}, {"sequence", ""}});
                } catch (const Error& e) {
                    throw Error(file + ": " + tracker.json_path + ": variant '" + variant.name +
                                "': " + e.what());
                }
            }
            if (!names.insert(variant.name).second || !ids.insert(variant.id).second)
                throw Error(file + ": " + tracker.json_path + ": a second tracker variant named '" +
                            variant.name + "' (give each tracker entry a distinct \"name\")");
            variants.push_back(std::move(variant));
        };
        auto base = [&] {
            Variant variant;
            variant.plugin = plugin;
            variant.tracker_type = type->name;
            variant.overrides = tracker.parameters;
            return variant;
        };

        // A list sweep: one variant per point, named by the point or by its parameters.
        for (const SweepPoint& point : tracker.points) {
            Variant variant = base();
            std::string suffix;
            for (const auto& item : point.parameters.items()) {
                CheckParameter(file + ": " + point.json_path + ".parameters." + item.key(),
                               defaults, item.key(), item.value(), label, *type);
                variant.overrides[item.key()] = item.value();
                suffix += (suffix.empty() ? "" : ",") + item.key() + "=" + ValueText(item.value());
            }
            variant.name = !point.name.empty()
                               ? point.name
                               : tracker.name + (suffix.empty() ? "" : "[" + suffix + "]");
            add(std::move(variant));
        }
        if (!tracker.points.empty()) continue;

        // Grid over the swept keys (std::map order), odometer style.
        std::vector<size_t> index(tracker.sweep.size(), 0);
        while (true) {
            Variant variant = base();
            std::string suffix;
            size_t k = 0;
            for (const auto& [key, values] : tracker.sweep) {
                variant.overrides[key] = values[index[k]];
                suffix += (suffix.empty() ? "" : ",") + key + "=" + ValueText(values[index[k]]);
                ++k;
            }
            variant.name = tracker.name + (suffix.empty() ? "" : "[" + suffix + "]");
            add(std::move(variant));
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
