#include "harness/plugin/ParameterSchema.h"

#include <cmath>
#include <set>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

using nlohmann::json;

namespace {

const std::set<std::string> kTypes{"boolean", "integer", "number", "string", "array", "object"};
const std::set<std::string> kFields{"key", "type",          "default",       "description", "min",
                                    "max", "exclusive_min", "exclusive_max", "choices"};

bool OfType(const json& value, const std::string& type) {
    if (type == "number") return value.is_number();
    return SchemaTypeOf(value) == type;
}

// A bound as JSON: integral values as integers (1, not 1.0).
json BoundJson(double value) {
    if (std::floor(value) == value && std::fabs(value) < 1e15) return static_cast<long long>(value);
    return value;
}

std::string Number(double value) { return BoundJson(value).dump(); }

std::optional<double> Bound(const json& entry, const char* field, const std::string& where,
                            const std::string& type) {
    if (!entry.contains(field)) return std::nullopt;
    const json& bound = entry.at(field);
    if (type != "integer" && type != "number")
        throw Error(where + ": '" + field + "' is only for integer and number parameters, not " +
                    type);
    if (!bound.is_number() || !std::isfinite(bound.get<double>()))
        throw Error(where + ": '" + field + "' must be a finite number");
    return bound.get<double>();
}

}  // namespace

std::string SchemaTypeOf(const json& value) {
    switch (value.type()) {
        case json::value_t::boolean: return "boolean";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned: return "integer";
        case json::value_t::number_float: return "number";
        case json::value_t::string: return "string";
        case json::value_t::array: return "array";
        case json::value_t::object: return "object";
        default: return "null";
    }
}

std::string ParameterProblem(const ParameterSpec& spec, const json& value) {
    if (!OfType(value, spec.type))
        return "must be " + std::string(spec.type == "integer" ? "an " : "a ") + spec.type +
               ", got " + value.dump();
    if (value.is_number()) {
        const double v = value.get<double>();
        if (spec.min && !(v >= *spec.min))
            return "must be >= " + Number(*spec.min) + ", got " + value.dump();
        if (spec.max && !(v <= *spec.max))
            return "must be <= " + Number(*spec.max) + ", got " + value.dump();
        if (spec.exclusive_min && !(v > *spec.exclusive_min))
            return "must be > " + Number(*spec.exclusive_min) + ", got " + value.dump();
        if (spec.exclusive_max && !(v < *spec.exclusive_max))
            return "must be < " + Number(*spec.exclusive_max) + ", got " + value.dump();
    }
    if (spec.choices) {
        for (const json& choice : *spec.choices)
            if (choice == value) return "";
        std::string list;
        for (const json& choice : *spec.choices) list += (list.empty() ? "" : ", ") + choice.dump();
        return "must be one of " + list + ", got " + value.dump();
    }
    return "";
}

std::vector<ParameterSpec> ParseParameterSchema(const std::string& text, const json& defaults) {
    const json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded()) throw Error("parameter schema is not valid JSON");
    if (!doc.is_array())
        throw Error("parameter schema must be a JSON array, got " + std::string(doc.type_name()));
    std::vector<ParameterSpec> schema;
    std::set<std::string> keys;
    for (size_t i = 0; i < doc.size(); ++i) {
        const json& entry = doc[i];
        std::string where = "parameter schema[" + std::to_string(i) + "]";
        if (!entry.is_object()) throw Error(where + " must be an object");
        for (const auto& item : entry.items())
            if (!kFields.count(item.key()))
                throw Error(where + ": unknown field '" + item.key() +
                            "' (known: key, type, default, description, min, max, "
                            "exclusive_min, exclusive_max, choices)");
        ParameterSpec spec;
        for (const char* field : {"key", "type", "description"}) {
            if (!entry.contains(field) || !entry.at(field).is_string() ||
                entry.at(field).get<std::string>().empty())
                throw Error(where + ": '" + field + "' must be a non-empty string");
        }
        spec.key = entry.at("key").get<std::string>();
        where += " ('" + spec.key + "')";
        spec.type = entry.at("type").get<std::string>();
        spec.description = entry.at("description").get<std::string>();
        if (!kTypes.count(spec.type))
            throw Error(where + ": type '" + spec.type +
                        "' is not one of boolean, integer, number, string, array, object");
        if (spec.description.find('\n') != std::string::npos)
            throw Error(where + ": the description must be one line");
        if (!keys.insert(spec.key).second) throw Error(where + ": the key is listed twice");
        if (!entry.contains("default")) throw Error(where + ": 'default' is missing");
        spec.default_value = entry.at("default");
        spec.min = Bound(entry, "min", where, spec.type);
        spec.max = Bound(entry, "max", where, spec.type);
        spec.exclusive_min = Bound(entry, "exclusive_min", where, spec.type);
        spec.exclusive_max = Bound(entry, "exclusive_max", where, spec.type);
        if (entry.contains("choices")) {
            const json& choices = entry.at("choices");
            if (!choices.is_array() || choices.empty())
                throw Error(where + ": 'choices' must be a non-empty array");
            for (const json& choice : choices)
                if (!OfType(choice, spec.type))
                    throw Error(where + ": choice " + choice.dump() + " is not of type " +
                                spec.type);
            spec.choices = choices;
        }
        if (!defaults.contains(spec.key))
            throw Error(where + ": no such key in the default parameters");
        if (defaults.at(spec.key) != spec.default_value)
            throw Error(where + ": default " + spec.default_value.dump() +
                        " differs from the default parameters' " + defaults.at(spec.key).dump());
        if (const std::string problem = ParameterProblem(spec, spec.default_value);
            !problem.empty())
            throw Error(where + ": the default " + problem.substr(0, problem.find(", got")));
        schema.push_back(std::move(spec));
    }
    for (const auto& item : defaults.items())
        if (!keys.count(item.key()))
            throw Error("parameter schema has no entry for the default parameter '" + item.key() +
                        "'");
    return schema;
}

std::string DescribeRange(const ParameterSpec& spec) {
    std::string text = spec.type;
    const bool closed = spec.min && spec.max;
    if (closed) text += " in [" + Number(*spec.min) + ", " + Number(*spec.max) + "]";
    else if (spec.min) text += " >= " + Number(*spec.min);
    else if (spec.max) text += " <= " + Number(*spec.max);
    if (spec.exclusive_min) text += " > " + Number(*spec.exclusive_min);
    if (spec.exclusive_max) text += " < " + Number(*spec.exclusive_max);
    if (spec.choices) {
        std::string list;
        for (const json& choice : *spec.choices) list += (list.empty() ? "" : ", ") + choice.dump();
        text += ", one of " + list;
    }
    return text;
}

nlohmann::ordered_json ParameterSchemaJson(const std::vector<ParameterSpec>& schema) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const ParameterSpec& spec : schema) {
        nlohmann::ordered_json entry;
        entry["key"] = spec.key;
        entry["type"] = spec.type;
        entry["default"] = spec.default_value;
        if (spec.min) entry["min"] = BoundJson(*spec.min);
        if (spec.max) entry["max"] = BoundJson(*spec.max);
        if (spec.exclusive_min) entry["exclusive_min"] = BoundJson(*spec.exclusive_min);
        if (spec.exclusive_max) entry["exclusive_max"] = BoundJson(*spec.exclusive_max);
        if (spec.choices) entry["choices"] = *spec.choices;
        entry["description"] = spec.description;
        out.push_back(std::move(entry));
    }
    return out;
}

}  // namespace rgbdbench::harness
