// The JSON face of an OpenCV Params struct: which of its fields a config may set, under which
// key, and what each one means. Each tracker type lists every exposed field once, in one table;
// from that table come both the default-parameter JSON (written from a default-constructed
// OpenCV Params, so every default is OpenCV's own and cannot drift from the library) and the
// strict parser (an unknown key, a wrong type or an unknown choice is a BadParameters error
// naming the key and the tracker type).
#pragma once

#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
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

// One field of Params exposed to JSON.
template <class Params>
struct ParameterField {
    using Member = std::variant<bool Params::*, int Params::*, float Params::*,
                                std::string Params::*, NamedChoice<Params>>;
    std::string key;      // the JSON key; OpenCV's own field name wherever possible
    Member member;        // where the value goes
    std::string meaning;  // one line, with the unit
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
        for (const auto& item : json.items()) {
            // Named, not a structured binding: C++17 lambdas cannot capture those (clang).
            const std::string& key = item.key();
            const nlohmann::json& value = item.value();
            const ParameterField<Params>* field = Find(key);
            if (field == nullptr) throw UnknownParameter(key, owner_, KnownKeys());
            std::visit([&](const auto& member) { Read(value, member, key, defaults); },
                       field->member);
        }
        return defaults;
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
