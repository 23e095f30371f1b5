#include "TraxParameters.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <rgbdbench/plugin.hpp>

#include "ParameterTable.h"

namespace rgbdbench::trax {

namespace {

constexpr const char* kOwner = "trax/trax";
// A function, not a namespace-scope vector: the plugin table calls TraxParameterSchemaJson()
// while the library's statics are being initialised, in an order no one controls.
const std::vector<std::string>& ImageFormats() {
    static const std::vector<std::string> formats = {"auto", "path", "memory", "buffer"};
    return formats;
}
constexpr double kMaxTimeoutS = 86400.0;

BadParameters Wrong(const std::string& key, const std::string& expected,
                    const nlohmann::json& got) {
    return BadParameters("parameter '" + key + "' for " + kOwner + " must be " + expected +
                         ", got " + got.dump());
}

}  // namespace

TraxParameters ParseTraxParameters(const std::string& text) {
    const nlohmann::json json = trackers::ParseJsonObject(text, kOwner);
    TraxParameters p;
    for (const auto& [key, value] : json.items()) {
        if (key == "command") {
            if (!value.is_array()) throw Wrong(key, "an array of strings", value);
            p.command.clear();
            for (const auto& item : value) {
                if (!item.is_string()) throw Wrong(key, "an array of strings", value);
                p.command.push_back(item.get<std::string>());
            }
        } else if (key == "environment") {
            if (!value.is_object()) throw Wrong(key, "an object of strings", value);
            p.environment.clear();
            for (const auto& [name, setting] : value.items()) {
                if (!setting.is_string()) throw Wrong(key + "." + name, "a string", setting);
                if (name.empty() || name.find('=') != std::string::npos)
                    throw Wrong(key, "an object whose keys are variable names (no '=')", value);
                p.environment.emplace_back(name, setting.get<std::string>());
            }
        } else if (key == "working_directory") {
            if (!value.is_string()) throw Wrong(key, "a string", value);
            p.working_directory = value.get<std::string>();
        } else if (key == "timeout_s" || key == "startup_timeout_s") {
            if (!value.is_number() || !(value.get<double>() >= 0) ||
                !(value.get<double>() <= kMaxTimeoutS))
                throw Wrong(key, "a number of seconds in [0, 86400] (0: no limit)", value);
            (key == "timeout_s" ? p.timeout_s : p.startup_timeout_s) = value.get<double>();
        } else if (key == "image_format") {
            if (!value.is_string() || std::find(ImageFormats().begin(), ImageFormats().end(),
                                                value.get<std::string>()) == ImageFormats().end())
                throw Wrong(key, "one of \"auto\", \"path\", \"memory\", \"buffer\"", value);
            p.image_format = value.get<std::string>();
        } else {
            throw trackers::UnknownParameter(key, kOwner,
                                             "command, environment, working_directory, timeout_s, "
                                             "startup_timeout_s, image_format");
        }
    }
    if (p.command.empty() || p.command[0].empty())
        throw BadParameters(
            std::string("parameter 'command' for ") + kOwner +
            " must name the tracker program, e.g. [\"python3\", \"my_tracker.py\"]");
    return p;
}

const char* TraxDefaultParametersJson() {
    static const std::string json = [] {
        const TraxParameters d;
        nlohmann::ordered_json out;
        out["command"] = nlohmann::ordered_json::array();
        out["environment"] = nlohmann::ordered_json::object();
        out["working_directory"] = d.working_directory;
        out["timeout_s"] = d.timeout_s;
        out["startup_timeout_s"] = d.startup_timeout_s;
        out["image_format"] = d.image_format;
        return out.dump();
    }();
    return json.c_str();
}

const char* TraxParameterSchemaJson() {
    static const std::string json = [] {
        const nlohmann::ordered_json d = nlohmann::ordered_json::parse(TraxDefaultParametersJson());
        nlohmann::ordered_json schema = nlohmann::ordered_json::array();
        const auto add = [&](const char* key, const char* type, const char* description) {
            nlohmann::ordered_json entry;
            entry["key"] = key;
            entry["type"] = type;
            entry["default"] = d.at(key);
            entry["description"] = description;
            schema.push_back(std::move(entry));
            return &schema.back();
        };
        add("command", "array",
            "the tracker program and its arguments, e.g. [\"python3\", \"my_tracker.py\"]; "
            "required");
        add("environment", "object",
            "environment variables set for the program, {\"NAME\": \"value\"}");
        add("working_directory", "string",
            "folder the program runs in (relative paths in command start there); \"\" = "
            "rgbdbench's");
        for (const auto& [key, description] :
             {std::pair{"timeout_s",
                        "longest wait for the reply to a frame after the first, s; 0 = "
                        "no limit; longer fails the job"},
              std::pair{"startup_timeout_s",
                        "longest wait for the hello and the reply to the first "
                        "frame (start-up, model loading), s; 0 = no limit"}}) {
            nlohmann::ordered_json* timeout = add(key, "number", description);
            (*timeout)["min"] = 0;
            (*timeout)["max"] = kMaxTimeoutS;
        }
        nlohmann::ordered_json* format =
            add("image_format", "string",
                "how images are sent: auto (the frame's files where TraX allows, else raw "
                "pixels), path, memory or buffer");
        (*format)["choices"] = ImageFormats();
        return schema.dump();
    }();
    return json.c_str();
}

}  // namespace rgbdbench::trax
