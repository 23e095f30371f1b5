// Strict reading of JSON objects: every value is read by name with its type checked, and Finish()
// rejects keys nobody asked for. Every error names the file and the JSON path
// ("configs/x.json: trackers[1].parameters.padding: expected a number, found string").
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace rgbdbench::harness {

// Human-readable JSON type name: "string", "number", "object", ...
std::string JsonTypeName(const nlohmann::json& value);

class JsonObjectReader {
public:
    // `where` is the file (or other source) for messages; `path` the JSON path of `object`
    // ("" for the document root). Throws Error if `object` is not an object.
    JsonObjectReader(const nlohmann::json& object, std::string where, std::string path);

    bool Has(const std::string& key) const;
    const std::string& Where() const { return where_; }
    // The JSON path of a key of this object, e.g. "trackers[0].type".
    std::string PathOf(const std::string& key) const;
    std::string ErrorPrefix(const std::string& key) const;

    const nlohmann::json& RequiredValue(const std::string& key);
    const nlohmann::json* OptionalValue(const std::string& key);

    template <class T>
    T Required(const std::string& key) {
        return Convert<T>(RequiredValue(key), key);
    }
    template <class T>
    T Optional(const std::string& key, T fallback) {
        const nlohmann::json* value = OptionalValue(key);
        return value ? Convert<T>(*value, key) : fallback;
    }
    // A nested object, read with the same strictness.
    JsonObjectReader Object(const std::string& key);

    // Throws Error naming the first unknown key and the known ones.
    void Finish() const;

    template <class T>
    T Convert(const nlohmann::json& value, const std::string& key) const;

private:
    const nlohmann::json& object_;
    std::string where_;
    std::string path_;
    std::set<std::string> known_;
};

// The supported value types (defined in JsonReader.cpp).
template <>
std::string JsonObjectReader::Convert<std::string>(const nlohmann::json&, const std::string&) const;
template <>
bool JsonObjectReader::Convert<bool>(const nlohmann::json&, const std::string&) const;
template <>
double JsonObjectReader::Convert<double>(const nlohmann::json&, const std::string&) const;
template <>
int JsonObjectReader::Convert<int>(const nlohmann::json&, const std::string&) const;
template <>
std::vector<std::string> JsonObjectReader::Convert<std::vector<std::string>>(
    const nlohmann::json&, const std::string&) const;

}  // namespace rgbdbench::harness
