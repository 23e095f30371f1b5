#include "harness/results/RunManifest.h"

#include "harness/common/Error.h"
#include "harness/results/BoxJson.h"

namespace rgbdbench::harness {

using nlohmann::json;

std::string SequenceLabel(const ManifestSequence& sequence, const RunManifest& manifest) {
    for (const ManifestSequence& other : manifest.sequences)
        if (other.name == sequence.name && other.dataset != sequence.dataset)
            return sequence.dataset + "/" + sequence.name;
    return sequence.name;
}

json ToJson(const RunManifest& m) {
    json variants = json::array();
    for (const auto& v : m.variants)
        variants.push_back({{"name", v.name},
                            {"id", v.id},
                            {"plugin", v.plugin},
                            {"plugin_version", v.plugin_version},
                            {"tracker_type", v.tracker_type},
                            {"parameters", v.parameters}});
    json sequences = json::array();
    for (const auto& s : m.sequences) {
        sequences.push_back({{"dataset", s.dataset},
                             {"name", s.name},
                             {"fingerprint", s.fingerprint},
                             {"frames", s.frames},
                             {"ground_truth", BoxesToJson(s.ground_truth)},
                             {"ground_truth_file", s.ground_truth_file},
                             {"ground_truth_note", s.ground_truth_note},
                             {"categories", s.categories}});
        if (s.image_size.Known())
            sequences.back()["image_size"] = {s.image_size.width, s.image_size.height};
    }
    return {{"format", "rgbdbench-run"},    {"format_version", 1},
            {"experiment", m.experiment},   {"description", m.description},
            {"config_file", m.config_file}, {"profiles", m.profiles},
            {"published", m.published},     {"variants", variants},
            {"sequences", sequences}};
}

RunManifest RunManifestFromJson(const json& d, const std::string& where) {
    try {
        if (!d.is_object() || d.value("format", "") != "rgbdbench-run")
            throw Error(where + ": not an rgbdbench run manifest");
        if (IntegerFromJson(d.at("format_version"), where + ": format_version", 0, 1 << 30) != 1)
            throw Error(where + ": run manifest format version " + d.at("format_version").dump() +
                        ", expected 1");
        RunManifest m;
        m.experiment = d.at("experiment").get<std::string>();
        m.description = d.at("description").get<std::string>();
        m.config_file = d.at("config_file").get<std::string>();
        m.profiles = d.at("profiles").get<std::vector<std::string>>();
        if (d.contains("published"))
            m.published = d.at("published").get<std::vector<std::string>>();
        for (const json& v : d.at("variants"))
            m.variants.push_back({v.at("name").get<std::string>(), v.at("id").get<std::string>(),
                                  v.at("plugin").get<std::string>(),
                                  v.at("plugin_version").get<std::string>(),
                                  v.at("tracker_type").get<std::string>(), v.at("parameters")});
        for (size_t i = 0; i < d.at("sequences").size(); ++i) {
            const json& s = d.at("sequences")[i];
            ManifestSequence seq;
            seq.dataset = s.at("dataset").get<std::string>();
            seq.name = s.at("name").get<std::string>();
            seq.fingerprint = s.at("fingerprint").get<std::string>();
            seq.frames = IntegerFromJson(s.at("frames"),
                                         where + ": sequences[" + std::to_string(i) + "].frames", 1,
                                         1 << 30);
            seq.ground_truth =
                BoxesFromJson(s.at("ground_truth"),
                              where + ": sequences[" + std::to_string(i) + "].ground_truth");
            seq.ground_truth_file = s.at("ground_truth_file").get<std::string>();
            seq.ground_truth_note = s.at("ground_truth_note").get<std::string>();
            seq.categories = s.at("categories").get<std::vector<std::string>>();
            if (s.contains("image_size")) {  // [width, height]; older manifests have none
                const std::string at = where + ": sequences[" + std::to_string(i) + "].image_size";
                const json& size = s.at("image_size");
                if (!size.is_array() || size.size() != 2)
                    throw Error(at + ": expected [width, height]");
                seq.image_size = {IntegerFromJson(size[0], at + "[0]", 1, 1 << 20),
                                  IntegerFromJson(size[1], at + "[1]", 1, 1 << 20)};
            }
            m.sequences.push_back(std::move(seq));
        }
        return m;
    } catch (const json::exception& e) {
        throw Error(where + ": malformed run manifest: " + e.what());
    }
}

}  // namespace rgbdbench::harness
