// The JSON face of an OpenCV Params struct: which of its fields a config may set, under which
// key, what each one means and which values it takes. Each tracker type lists every exposed
// field once, in one table; from that table come the default-parameter JSON (written from a
// default-constructed OpenCV Params, so every default is OpenCV's own and cannot drift from the
// library), the parameter schema the plugin publishes (plugin_abi.h) and the strict parser (an
// unknown key, a wrong type, a value out of range or an unknown choice is a BadParameters error
// naming the key and the tracker type).
#pragma once

#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <rgbdbench/plugin.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace rgbdbench::trackers {

// The parameter text as a JSON object. Throws BadParameters naming owner (e.g. "opencv/csrt").
inline nlohmann::json ParseJsonObject(const std::string& text, const std::string& owner) {
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw BadParameters("parameters for " + owner + " are not valid JSON: " + e.what());
    }
    if (!json.is_object())
        throw BadParameters("parameters for " + owner + " must be a JSON object, got " +
                            json.type_name());
    return json;
}

// The error for a key the tracker type does not have; known is "a, b, c" or "(none)".
inline BadParameters UnknownParameter(const std::string& key, const std::string& owner,
                                      const std::string& known) {
    return BadParameters("unknown parameter '" + key + "' for " + owner + "; known: " + known);
}

// An int field of Params that JSON sets by name, e.g. KCF's descriptor bit masks ("gray", "cn").
template <class Params>
struct NamedChoice {
    int Params::*member;
    std::vector<std::pair<std::string, int>> choices;  // JSON string -> value of the field
};

// The values a number or string field takes; unset bounds are open.
struct Limits {
    std::optional<double> min, max;                      // inclusive
    std::optional<double> exclusive_min, exclusive_max;  // strict
    std::vector<std::string> choices;                    // string fields: the allowed values
};
inline Limits AtLeast(double v) { Limits l; l.min = v; return l; }
inline Limits Above(double v) { Limits l; l.exclusive_min = v; return l; }
inline Limits Between(double lo, double hi) { Limits l; l.min = lo; l.max = hi; return l; }
inline Limits OneOf(std::vector<std::string> choices) { Limits l; l.choices = std::move(choices); return l; }

// One field of Params exposed to JSON.
template <class Params>
struct ParameterField {
    using Member = std::variant<bool Params::*, int Params::*, float Params::*,
                                std::string Params::*, NamedChoice<Params>>;
    std::string key;      // the JSON key; OpenCV's own field name wherever possible
    Member member;        // where the value goes
    std::string meaning;  // one line, with the unit
    Limits limits{};      // checked by Parse, published in the schema
};

// Invariant: keys are unique (checked by the constructor).
template <class Params>
class ParameterTable {
public:
    // owner names the tracker type in messages, e.g. "opencv/csrt".
    ParameterTable(std::string owner, std::vector<ParameterField<Params>> fields)
        : owner_(std::move(owner)), fields_(std::move(fields)) {
        for (size_t i = 0; i < fields_.size(); ++i)
            for (size_t j = i + 1; j < fields_.size(); ++j)
                if (fields_[i].key == fields_[j].key)
                    throw std::logic_error(owner_ + ": parameter '" + fields_[i].key +
                                           "' is listed twice");
    }

    const std::string& Owner() const { return owner_; }
    const std::vector<ParameterField<Params>>& Fields() const { return fields_; }

    // The exposed fields of p as a JSON object, in table order.
    std::string ToJson(const Params& p) const {
        nlohmann::ordered_json out = nlohmann::ordered_json::object();
        for (const auto& field : fields_) {
            std::visit([&](const auto& member) { out[field.key] = Write(p, member, field.key); },
                       field.member);
        }
        return out.dump();
    }

    // defaults overridden by the keys of the JSON object text. Throws BadParameters.
    Params Parse(const std::string& text, Params defaults) const {
        const nlohmann::json json = ParseJsonObject(text, owner_);
        for (const auto& [key, value] : json.items()) {
            const ParameterField<Params>* field = Find(key);
            if (field == nullptr) throw UnknownParameter(key, owner_, KnownKeys());
            std::visit([&](const auto& member) { Read(value, member, key, defaults); },
                       field->member);
            CheckLimits(*field, value);
        }
        return defaults;
    }

    // The parameter schema (plugin_abi.h, RgbdbenchTrackerType::parameter_schema) of the exposed
    // fields, with the defaults of p, in table order.
    std::string SchemaJson(const Params& p) const {
        const nlohmann::ordered_json defaults = nlohmann::ordered_json::parse(ToJson(p));
        nlohmann::ordered_json schema = nlohmann::ordered_json::array();
        for (const auto& field : fields_) {
            nlohmann::ordered_json entry;
            entry["key"] = field.key;
            entry["type"] = std::visit([](const auto& member) { return TypeName(member); },
                                       field.member);
            entry["default"] = defaults.at(field.key);
            const Limits& l = field.limits;
            if (l.min) entry["min"] = Bound(*l.min);
            if (l.max) entry["max"] = Bound(*l.max);
            if (l.exclusive_min) entry["exclusive_min"] = Bound(*l.exclusive_min);
            if (l.exclusive_max) entry["exclusive_max"] = Bound(*l.exclusive_max);
            if (!l.choices.empty()) entry["choices"] = l.choices;
            if (const auto* c = std::get_if<NamedChoice<Params>>(&field.member)) {
                nlohmann::ordered_json names = nlohmann::ordered_json::array();
                for (const auto& choice : c->choices) names.push_back(choice.first);
                entry["choices"] = names;
            }
            entry["description"] = field.meaning;
            schema.push_back(std::move(entry));
        }
        return schema.dump();
    }

    // "a, b, c".
    std::string KnownKeys() const {
        std::string keys;
        for (const auto& field : fields_) keys += (keys.empty() ? "" : ", ") + field.key;
        return keys;
    }

    // Throws BadParameters "parameter 'key' for owner must be <requirement>" unless ok.
    void Require(bool ok, const std::string& key, const std::string& requirement) const {
        if (!ok)
            throw BadParameters("parameter '" + key + "' for " + owner_ + " must be " +
                                requirement);
    }

private:
    const ParameterField<Params>* Find(const std::string& key) const {
        for (const auto& field : fields_)
            if (field.key == key) return &field;
        return nullptr;
    }

    static const char* TypeName(bool Params::*) { return "boolean"; }
    static const char* TypeName(int Params::*) { return "integer"; }
    static const char* TypeName(float Params::*) { return "number"; }
    static const char* TypeName(std::string Params::*) { return "string"; }
    static const char* TypeName(const NamedChoice<Params>&) { return "string"; }

    // A bound as JSON: integral values as integers.
    static nlohmann::ordered_json Bound(double v) {
        if (std::floor(v) == v && std::fabs(v) < 1e15) return static_cast<long long>(v);
        return v;
    }

    // The value (already read into Params, so of the right type) within the field's limits.
    void CheckLimits(const ParameterField<Params>& field, const nlohmann::json& value) const {
        const Limits& l = field.limits;
        const auto text = [](double v) { return Bound(v).dump(); };
        if (value.is_number()) {
            const double v = value.get<double>();
            if (l.min && !(v >= *l.min))
                throw BadParameters(Wrong(field.key, (">= " + text(*l.min)).c_str(), value));
            if (l.max && !(v <= *l.max))
                throw BadParameters(Wrong(field.key, ("<= " + text(*l.max)).c_str(), value));
            if (l.exclusive_min && !(v > *l.exclusive_min))
                throw BadParameters(Wrong(field.key, ("> " + text(*l.exclusive_min)).c_str(), value));
            if (l.exclusive_max && !(v < *l.exclusive_max))
                throw BadParameters(Wrong(field.key, ("< " + text(*l.exclusive_max)).c_str(), value));
        }
        if (!l.choices.empty() && value.is_string()) {
            std::string names;
            for (const auto& choice : l.choices) {
                if (value.get<std::string>() == choice) return;
                names += (names.empty() ? "\"" : ", \"") + choice + "\"";
            }
            throw BadParameters(Wrong(field.key, ("one of " + names).c_str(), value));
        }
    }

    std::string Wrong(const std::string& key, const char* expected,
                      const nlohmann::json& got) const {
        return "parameter '" + key + "' for " + owner_ + " must be " + expected + ", got " +
               got.dump();
    }

    // The shortest decimal that reads back as the same float, so 0.02f is written 0.02 rather
    // than 0.019999999552965164 and parsing the default JSON gives back exactly OpenCV's value.
    static double ShortestDecimal(float value) {
        char text[64];
        const auto written = std::to_chars(text, text + sizeof(text), value);
        double decimal = 0.0;
        std::from_chars(text, written.ptr, decimal);
        return decimal;
    }

    static nlohmann::ordered_json Write(const Params& p, bool Params::*m, const std::string&) {
        return p.*m;
    }
    static nlohmann::ordered_json Write(const Params& p, int Params::*m, const std::string&) {
        return p.*m;
    }
    static nlohmann::ordered_json Write(const Params& p, float Params::*m, const std::string&) {
        return ShortestDecimal(p.*m);
    }
    static nlohmann::ordered_json Write(const Params& p, std::string Params::*m,
                                        const std::string&) {
        return p.*m;
    }
    nlohmann::ordered_json Write(const Params& p, const NamedChoice<Params>& c,
                                 const std::string& key) const {
        for (const auto& [name, value] : c.choices)
            if (value == p.*(c.member)) return name;
        // OpenCV changed a default to a value we have no name for: fail loudly at load.
        throw std::logic_error(owner_ + ": default of '" + key + "' (" +
                               std::to_string(p.*(c.member)) + ") has no name");
    }

    void Read(const nlohmann::json& v, bool Params::*m, const std::string& key, Params& p) const {
        if (!v.is_boolean()) throw BadParameters(Wrong(key, "true or false", v));
        p.*m = v.get<bool>();
    }
    void Read(const nlohmann::json& v, int Params::*m, const std::string& key, Params& p) const {
        const bool fits =
            (v.is_number_unsigned() &&
             v.get<uint64_t>() <= static_cast<uint64_t>(std::numeric_limits<int>::max())) ||
            (v.is_number_integer() && !v.is_number_unsigned() &&
             v.get<int64_t>() >= std::numeric_limits<int>::min() &&
             v.get<int64_t>() <= std::numeric_limits<int>::max());
        if (!fits) throw BadParameters(Wrong(key, "an integer", v));
        p.*m = static_cast<int>(v.get<int64_t>());
    }
    void Read(const nlohmann::json& v, float Params::*m, const std::string& key, Params& p) const {
        if (!v.is_number()) throw BadParameters(Wrong(key, "a number", v));
        const float value = static_cast<float>(v.get<double>());
        if (!std::isfinite(value)) throw BadParameters(Wrong(key, "a finite 32-bit float", v));
        p.*m = value;
    }
    void Read(const nlohmann::json& v, std::string Params::*m, const std::string& key,
              Params& p) const {
        if (!v.is_string()) throw BadParameters(Wrong(key, "a string", v));
        p.*m = v.get<std::string>();
    }
    void Read(const nlohmann::json& v, const NamedChoice<Params>& c, const std::string& key,
              Params& p) const {
        std::string names;
        for (const auto& [name, value] : c.choices) {
            if (v.is_string() && v.get<std::string>() == name) {
                p.*(c.member) = value;
                return;
            }
            names += (names.empty() ? "\"" : ", \"") + name + "\"";
        }
        throw BadParameters(Wrong(key, ("one of " + names).c_str(), v));
    }

    std::string owner_;
    std::vector<ParameterField<Params>> fields_;
};

}  // namespace rgbdbench::trackers
