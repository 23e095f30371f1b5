// Experiment configs (ParseExperimentConfig): JSON paths in every refusal, never a crash.
#include <nlohmann/json.hpp>

#include "FuzzTarget.h"
#include "harness/common/JsonFile.h"
#include "harness/config/ExperimentConfig.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace rgbdbench::harness;
    return rgbdbench::fuzz::RunParser(data, size, [](const std::string& text) {
        // As the harness reads every JSON file: duplicate keys refused with their path.
        const nlohmann::json document = ParseJsonText(text, "/fuzz/config.json");
        ParseExperimentConfig(document, "/fuzz/config.json");
    });
}
