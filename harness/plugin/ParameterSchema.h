// A tracker type's parameter schema (RgbdbenchTrackerType::parameter_schema): per parameter its
// key, JSON type, default, optional range or choices and a one-line description. Read and
// checked against the type's default parameters when a plugin is loaded; configured values are
// checked against it when a config is read, so an out-of-range value is a config error naming
// its JSON path instead of a failed job.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rgbdbench::harness {

struct ParameterSpec {
    std::string key;
    std::string type;  // "boolean", "integer", "number", "string", "array" or "object"
    nlohmann::json default_value;
    std::string description;
    std::optional<double> min, max;                      // inclusive
    std::optional<double> exclusive_min, exclusive_max;  // strict
    std::optional<nlohmann::json> choices;               // an array of the allowed values
};

// Parses the schema text and checks it: a JSON array of objects with the fields above, keys
// unique and exactly those of defaults, each "default" equal to defaults' value, of its "type"
// and within its own range and choices. Throws Error(problem) saying which entry is wrong.
std::vector<ParameterSpec> ParseParameterSchema(const std::string& text,
                                                const nlohmann::json& defaults);

// "" when value is acceptable for spec, else why not ("must be >= 1, got 0").
std::string ParameterProblem(const ParameterSpec& spec, const nlohmann::json& value);

// The type and its constraints in words: "integer >= 1", "number in [0, 1]",
// "string, one of \"hann\", \"cheb\"".
std::string DescribeRange(const ParameterSpec& spec);

// The schema as JSON again (for `plugins --json`), fields in a fixed order.
nlohmann::ordered_json ParameterSchemaJson(const std::vector<ParameterSpec>& schema);

// The JSON type name a value has in the schema's vocabulary ("integer" for 3, "number" for 3.5).
std::string SchemaTypeOf(const nlohmann::json& value);

}  // namespace rgbdbench::harness
