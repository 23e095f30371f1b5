// The JSON face of a parameter struct: which of its fields a config may set, under which key,
// what each one means and which values it accepts. Each tracker type lists every exposed field
// once, in one table; from that table come the default-parameter JSON (written from a
// default-constructed struct, so that every default is the struct's own and cannot drift: for
// OpenCV's Params, OpenCV's), the parameter schema the plugin publishes (plugin_abi.h) and the
// strict parser (an unknown key, a wrong type, an unknown choice or a value out of the field's
// range is a BadParameters error naming the key and the tracker type).
//
// A field is a data member (&Params::x) or a member of a nested options struct
// (MemberPath<Params>(&Params::scale, &ScaleOptions::step)), so that a tracker can nest its
// components' option structs and still give each field one flat JSON key.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <rgbdbench/plugin.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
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

// The values a field accepts: for a number an interval, each end closed, open or absent; for
// a string field, optionally a list of the allowed values.
struct Range {
    std::optional<double> min, max;
    bool min_open = false, max_open = false;
    std::vector<std::string> choices;  // string fields: the allowed values (empty: any)

    static Range Any() { return {}; }
    static Range AtLeast(double lo) { return {lo, std::nullopt, false, false, {}}; }
    static Range Above(double lo) { return {lo, std::nullopt, true, false, {}}; }
    static Range Closed(double lo, double hi) { return {lo, hi, false, false, {}}; }    // [lo, hi]
    static Range LeftOpen(double lo, double hi) { return {lo, hi, true, false, {}}; }   // (lo, hi]
    static Range RightOpen(double lo, double hi) { return {lo, hi, false, true, {}}; }  // [lo, hi)
    static Range OneOf(std::vector<std::string> names) {
        Range r;
        r.choices = std::move(names);
        return r;
    }
    static Range UnitInterval() { return Closed(0, 1); }

    bool Bounded() const { return min.has_value() || max.has_value(); }
    bool Contains(double v) const {
        if (min && (min_open ? !(v > *min) : !(v >= *min))) return false;
        if (max && (max_open ? !(v < *max) : !(v <= *max))) return false;
        return true;
    }
    // "in [0, 1]", ">= 0", "> 0", "<= 5", "any number".
    std::string Text() const {
        if (min && max)
            return "in " + std::string(min_open ? "(" : "[") + Number(*min) + ", " + Number(*max) +
                   (max_open ? ")" : "]");
        if (min) return std::string(min_open ? "> " : ">= ") + Number(*min);
        if (max) return std::string(max_open ? "< " : "<= ") + Number(*max);
        return "any number";
    }

    // The shortest text that reads back as v.
    static std::string Number(double v) {
        char text[64];
        const auto written = std::to_chars(text, text + sizeof(text), v);
        return std::string(text, written.ptr);
    }
};

// The short spellings the OpenCV tables use.
inline Range AtLeast(double lo) { return Range::AtLeast(lo); }
inline Range Above(double lo) { return Range::Above(lo); }
inline Range Between(double lo, double hi) { return Range::Closed(lo, hi); }
inline Range OneOf(std::vector<std::string> names) { return Range::OneOf(std::move(names)); }

// Where a field of Params lives: one accessor that reaches it in a Params object.
template <class Params, class T>
class FieldRef {
public:
    // A data member of Params.
    FieldRef(T Params::*member)  // NOLINT(google-explicit-constructor): tables list &Params::x
        : get_([member](Params& p) -> T& { return p.*member; }) {}
    explicit FieldRef(std::function<T&(Params&)> get) : get_(std::move(get)) {}

    T& operator()(Params& p) const { return get_(p); }
    // Reading only: the accessor never writes.
    const T& operator()(const Params& p) const { return get_(const_cast<Params&>(p)); }

private:
    std::function<T&(Params&)> get_;
};

namespace detail {
template <class Object>
Object& Follow(Object& o) {
    return o;
}
template <class Object, class Member, class... Rest>
decltype(auto) Follow(Object& o, Member m, Rest... rest) {
    return Follow(o.*m, rest...);
}
}  // namespace detail

// A field nested in members of Params: MemberPath<P>(&P::scale, &ScaleOptions::step) is
// p.scale.step.
template <class Params, class... Members>
auto MemberPath(Members... members) {
    using T =
        std::remove_reference_t<decltype(detail::Follow(std::declval<Params&>(), members...))>;
    return FieldRef<Params, T>(
        std::function<T&(Params&)>([=](Params& p) -> T& { return detail::Follow(p, members...); }));
}

// An int field of Params that JSON sets by name, e.g. KCF's descriptor bit masks ("gray", "cn").
template <class Params>
struct NamedChoice {
    FieldRef<Params, int> member;  // &Params::x, or MemberPath<Params>(...) for a nested one
    std::vector<std::pair<std::string, int>> choices;  // JSON string -> value of the field
};

// One field of Params exposed to JSON.
template <class Params>
struct ParameterField {
    using Member =
        std::variant<FieldRef<Params, bool>, FieldRef<Params, int>, FieldRef<Params, float>,
                     FieldRef<Params, double>, FieldRef<Params, std::string>, NamedChoice<Params>>;
    std::string key;      // the JSON key; OpenCV's own field name wherever possible
    Member member;        // where the value goes
    std::string meaning;  // one line, with the unit
    Range range = {};     // the values accepted: checked by Parse, published by SchemaJson
};

// Invariant: keys are unique (checked by the constructor); ToJson refuses (std::logic_error) a
// value outside its field's range, so a default that breaks its own range fails at load.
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
            std::visit([&](const auto& member) { out[field.key] = Write(p, member, field); },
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
            std::visit([&](const auto& member) { Read(value, member, *field, defaults); },
                       field->member);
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
            entry["type"] =
                std::visit([](const auto& member) { return TypeName(member); }, field.member);
            entry["default"] = defaults.at(field.key);
            const Range& r = field.range;
            if (r.min) entry[r.min_open ? "exclusive_min" : "min"] = Bound(*r.min);
            if (r.max) entry[r.max_open ? "exclusive_max" : "max"] = Bound(*r.max);
            if (!r.choices.empty()) entry["choices"] = r.choices;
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

    static const char* TypeName(const FieldRef<Params, bool>&) { return "boolean"; }
    static const char* TypeName(const FieldRef<Params, int>&) { return "integer"; }
    static const char* TypeName(const FieldRef<Params, float>&) { return "number"; }
    static const char* TypeName(const FieldRef<Params, double>&) { return "number"; }
    static const char* TypeName(const FieldRef<Params, std::string>&) { return "string"; }
    static const char* TypeName(const NamedChoice<Params>&) { return "string"; }

    // A bound as JSON: integral values as integers.
    static nlohmann::ordered_json Bound(double v) {
        if (std::floor(v) == v && std::fabs(v) < 1e15) return static_cast<long long>(v);
        return v;
    }

    std::string Wrong(const std::string& key, const std::string& expected,
                      const nlohmann::json& got) const {
        return "parameter '" + key + "' for " + owner_ + " must be " + expected + ", got " +
               got.dump();
    }

    // The shortest decimal that reads back as the same float, so 0.02f is written 0.02 rather
    // than 0.019999999552965164 and parsing the default JSON gives back exactly the default.
    static double ShortestDecimal(float value) {
        char text[64];
        const auto written = std::to_chars(text, text + sizeof(text), value);
        double decimal = 0.0;
        std::from_chars(text, written.ptr, decimal);
        return decimal;
    }

    template <class T>
    nlohmann::ordered_json Write(const Params& p, const FieldRef<Params, T>& ref,
                                 const ParameterField<Params>& field) const {
        const T& value = ref(p);
        if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
            if (!field.range.Contains(static_cast<double>(value)))
                throw std::logic_error(owner_ + ": value of '" + field.key + "' is not " +
                                       field.range.Text());
        }
        if constexpr (std::is_same_v<T, float>) return ShortestDecimal(value);
        else return value;
    }
    nlohmann::ordered_json Write(const Params& p, const NamedChoice<Params>& c,
                                 const ParameterField<Params>& field) const {
        for (const auto& [name, value] : c.choices)
            if (value == c.member(p)) return name;
        // OpenCV changed a default to a value we have no name for: fail loudly at load.
        throw std::logic_error(owner_ + ": default of '" + field.key + "' (" +
                               std::to_string(c.member(p)) + ") has no name");
    }

    void CheckRange(double value, const nlohmann::json& v,
                    const ParameterField<Params>& field) const {
        if (!field.range.Contains(value))
            throw BadParameters(Wrong(field.key, field.range.Text(), v));
    }

    void Read(const nlohmann::json& v, const FieldRef<Params, bool>& ref,
              const ParameterField<Params>& field, Params& p) const {
        if (!v.is_boolean()) throw BadParameters(Wrong(field.key, "true or false", v));
        ref(p) = v.get<bool>();
    }
    void Read(const nlohmann::json& v, const FieldRef<Params, int>& ref,
              const ParameterField<Params>& field, Params& p) const {
        const bool fits =
            (v.is_number_unsigned() &&
             v.get<uint64_t>() <= static_cast<uint64_t>(std::numeric_limits<int>::max())) ||
            (v.is_number_integer() && !v.is_number_unsigned() &&
             v.get<int64_t>() >= std::numeric_limits<int>::min() &&
             v.get<int64_t>() <= std::numeric_limits<int>::max());
        if (!fits) throw BadParameters(Wrong(field.key, "an integer", v));
        const int value = static_cast<int>(v.get<int64_t>());
        CheckRange(value, v, field);
        ref(p) = value;
    }
    void Read(const nlohmann::json& v, const FieldRef<Params, float>& ref,
              const ParameterField<Params>& field, Params& p) const {
        if (!v.is_number()) throw BadParameters(Wrong(field.key, "a number", v));
        const float value = static_cast<float>(v.get<double>());
        if (!std::isfinite(value))
            throw BadParameters(Wrong(field.key, "a finite 32-bit float", v));
        CheckRange(value, v, field);
        ref(p) = value;
    }
    void Read(const nlohmann::json& v, const FieldRef<Params, double>& ref,
              const ParameterField<Params>& field, Params& p) const {
        if (!v.is_number()) throw BadParameters(Wrong(field.key, "a number", v));
        const double value = v.get<double>();
        if (!std::isfinite(value)) throw BadParameters(Wrong(field.key, "a finite number", v));
        CheckRange(value, v, field);
        ref(p) = value;
    }
    void Read(const nlohmann::json& v, const FieldRef<Params, std::string>& ref,
              const ParameterField<Params>& field, Params& p) const {
        if (!v.is_string()) throw BadParameters(Wrong(field.key, "a string", v));
        const auto& choices = field.range.choices;
        if (!choices.empty() &&
            std::find(choices.begin(), choices.end(), v.get<std::string>()) == choices.end()) {
            std::string names;
            for (const auto& name : choices) names += (names.empty() ? "\"" : ", \"") + name + "\"";
            throw BadParameters(Wrong(field.key, "one of " + names, v));
        }
        ref(p) = v.get<std::string>();
    }
    void Read(const nlohmann::json& v, const NamedChoice<Params>& c,
              const ParameterField<Params>& field, Params& p) const {
        std::string names;
        for (const auto& [name, value] : c.choices) {
            if (v.is_string() && v.get<std::string>() == name) {
                c.member(p) = value;
                return;
            }
            names += (names.empty() ? "\"" : ", \"") + name + "\"";
        }
        throw BadParameters(Wrong(field.key, "one of " + names, v));
    }

    std::string owner_;
    std::vector<ParameterField<Params>> fields_;
};

}  // namespace rgbdbench::trackers
