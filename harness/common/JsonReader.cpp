#include "harness/common/JsonReader.h"

#include <cmath>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

std::string JsonTypeName(const nlohmann::json& value) {
    switch (value.type()) {
        case nlohmann::json::value_t::null: return "null";
        case nlohmann::json::value_t::boolean: return "boolean";
        case nlohmann::json::value_t::string: return "string";
        case nlohmann::json::value_t::array: return "array";
        case nlohmann::json::value_t::object: return "object";
        case nlohmann::json::value_t::number_integer:
        case nlohmann::json::value_t::number_unsigned: return "integer";
        case nlohmann::json::value_t::number_float: return "number";
        default: return "value";
    }
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& object, std::string where,
                                   std::string path)
    : object_(object), where_(std::move(where)), path_(std::move(path)) {
    if (!object_.is_object())
        throw Error(where_ + ": " + (path_.empty() ? "the document" : path_) +
                    ": expected an object, found " + JsonTypeName(object_));
}

bool JsonObjectReader::Has(const std::string& key) const { return object_.contains(key); }

std::string JsonObjectReader::PathOf(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
}

std::string JsonObjectReader::ErrorPrefix(const std::string& key) const {
    return where_ + ": " + PathOf(key) + ": ";
}

const nlohmann::json& JsonObjectReader::RequiredValue(const std::string& key) {
    known_.insert(key);
    if (!object_.contains(key))
        throw Error(where_ + ": " + (path_.empty() ? "the document" : path_) +
                    ": missing required key '" + key + "'");
    return object_.at(key);
}

const nlohmann::json* JsonObjectReader::OptionalValue(const std::string& key) {
    known_.insert(key);
    return object_.contains(key) ? &object_.at(key) : nullptr;
}

JsonObjectReader JsonObjectReader::Object(const std::string& key) {
    return JsonObjectReader(RequiredValue(key), where_, PathOf(key));
}

void JsonObjectReader::Finish() const {
    for (const auto& item : object_.items()) {
        if (known_.count(item.key())) continue;
        std::string known;
        for (const auto& k : known_) known += (known.empty() ? "" : ", ") + k;
        throw Error(ErrorPrefix(item.key()) + "unknown key (known keys here: " + known + ")");
    }
}

template <>
std::string JsonObjectReader::Convert<std::string>(const nlohmann::json& v,
                                                   const std::string& key) const {
    if (!v.is_string())
        throw Error(ErrorPrefix(key) + "expected a string, found " + JsonTypeName(v));
    return v.get<std::string>();
}

template <>
bool JsonObjectReader::Convert<bool>(const nlohmann::json& v, const std::string& key) const {
    if (!v.is_boolean())
        throw Error(ErrorPrefix(key) + "expected true or false, found " + JsonTypeName(v));
    return v.get<bool>();
}

template <>
double JsonObjectReader::Convert<double>(const nlohmann::json& v, const std::string& key) const {
    if (!v.is_number())
        throw Error(ErrorPrefix(key) + "expected a number, found " + JsonTypeName(v));
    const double value = v.get<double>();
    if (!std::isfinite(value)) throw Error(ErrorPrefix(key) + "must be finite");
    return value;
}

template <>
int JsonObjectReader::Convert<int>(const nlohmann::json& v, const std::string& key) const {
    if (!v.is_number_integer())
        throw Error(ErrorPrefix(key) + "expected an integer, found " + JsonTypeName(v));
    const bool fits = v.is_number_unsigned() ? v.get<unsigned long long>() <= 2147483647ULL
                                             : v.get<long long>() >= -2147483647LL &&
                                                   v.get<long long>() <= 2147483647LL;
    if (!fits)
        throw Error(ErrorPrefix(key) + v.dump() +
                    " is outside the range of an integer here (-2147483647 to 2147483647)");
    return static_cast<int>(v.get<long long>());
}

template <>
std::vector<std::string> JsonObjectReader::Convert<std::vector<std::string>>(
    const nlohmann::json& v, const std::string& key) const {
    if (!v.is_array())
        throw Error(ErrorPrefix(key) + "expected an array of strings, found " + JsonTypeName(v));
    std::vector<std::string> values;
    for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_string())
            throw Error(where_ + ": " + PathOf(key) + "[" + std::to_string(i) +
                        "]: expected a string, found " + JsonTypeName(v[i]));
        values.push_back(v[i].get<std::string>());
    }
    return values;
}

}  // namespace rgbdbench::harness
