#include "harness/results/JobResult.h"

#include <cmath>

#include "harness/common/Error.h"
#include "harness/common/JsonReader.h"
#include "harness/results/BoxJson.h"

namespace rgbdbench::harness {

using nlohmann::json;

double JobResult::UpdateTimeSeconds() const {
    double total = 0;
    for (size_t i = 1; i < time_s.size(); ++i) total += time_s[i];
    return total;
}

namespace {

// JSON has no NaN: diagnostics that are not finite are stored as null.
json NumberOrNull(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

std::vector<double> ReadNumbers(const json& array, const std::string& where, size_t expected) {
    if (!array.is_array() || array.size() != expected)
        throw Error(where + ": expected an array of " + std::to_string(expected) + " numbers");
    std::vector<double> values;
    values.reserve(expected);
    for (const json& v : array) {
        if (v.is_null()) values.push_back(std::nan(""));
        else if (v.is_number()) values.push_back(v.get<double>());
        else throw Error(where + ": expected numbers, found " + JsonTypeName(v));
    }
    return values;
}

}  // namespace

json ToJson(const JobResult& r) {
    json confidence = json::array(), time = json::array();
    for (double c : r.confidence) confidence.push_back(NumberOrNull(c));
    for (double t : r.time_s) time.push_back(t);
    json diagnostics = json::object();
    for (const auto& [name, values] : r.diagnostics) {
        json list = json::array();
        for (double v : values) list.push_back(NumberOrNull(v));
        diagnostics[name] = list;
    }
    return json{
        {"format", "rgbdbench-job-result"},
        {"format_version", kJobResultFormatVersion},
        {"job_key", r.job_key},
        {"experiment", r.experiment},
        {"variant", r.variant},
        {"plugin",
         {{"name", r.plugin},
          {"version", r.plugin_version},
          {"file", r.plugin_file},
          {"hash", r.plugin_hash}}},
        {"tracker_type", r.tracker_type},
        {"parameters", r.parameters},
        {"dataset", r.dataset},
        {"sequence", {{"name", r.sequence}, {"fingerprint", r.sequence_fingerprint}}},
        {"harness_version", r.harness_version},
        {"created_utc", r.created_utc},
        {"status", r.ok ? "ok" : "failed"},
        {"error", r.error},
        {"frames",
         {{"box", BoxesToJson(r.boxes)},
          {"confidence", confidence},
          {"time_s", time},
          {"diagnostics", diagnostics}}},
    };
}

JobResult JobResultFromJson(const json& document, const std::string& where) {
    try {
        if (!document.is_object() || document.value("format", "") != "rgbdbench-job-result")
            throw Error(where + ": not an rgbdbench job result");
        const int version =
            IntegerFromJson(document.at("format_version"), where + ": format_version", 0, 1 << 30);
        if (version != kJobResultFormatVersion)
            throw Error(where + ": job result format version " + std::to_string(version) +
                        ", expected " + std::to_string(kJobResultFormatVersion));
        JobResult r;
        r.job_key = document.at("job_key").get<std::string>();
        r.experiment = document.at("experiment").get<std::string>();
        r.variant = document.at("variant").get<std::string>();
        const json& plugin = document.at("plugin");
        r.plugin = plugin.at("name").get<std::string>();
        r.plugin_version = plugin.at("version").get<std::string>();
        r.plugin_file = plugin.at("file").get<std::string>();
        r.plugin_hash = plugin.at("hash").get<std::string>();
        r.tracker_type = document.at("tracker_type").get<std::string>();
        r.parameters = document.at("parameters");
        r.dataset = document.at("dataset").get<std::string>();
        r.sequence = document.at("sequence").at("name").get<std::string>();
        r.sequence_fingerprint = document.at("sequence").at("fingerprint").get<std::string>();
        r.harness_version = document.at("harness_version").get<std::string>();
        r.created_utc = document.at("created_utc").get<std::string>();
        r.ok = document.at("status").get<std::string>() == "ok";
        r.error = document.at("error").get<std::string>();
        const json& frames = document.at("frames");
        r.boxes = BoxesFromJson(frames.at("box"), where + ": frames.box");
        const size_t n = r.boxes.size();
        r.confidence = ReadNumbers(frames.at("confidence"), where + ": frames.confidence", n);
        r.time_s = ReadNumbers(frames.at("time_s"), where + ": frames.time_s", n);
        for (const auto& [name, values] : frames.at("diagnostics").items())
            r.diagnostics[name] = ReadNumbers(values, where + ": frames.diagnostics." + name, n);
        return r;
    } catch (const json::exception& e) {
        throw Error(where + ": malformed job result: " + e.what());
    }
}

}  // namespace rgbdbench::harness
