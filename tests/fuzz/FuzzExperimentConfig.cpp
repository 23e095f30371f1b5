// Experiment configs (ParseExperimentConfig): JSON paths in every refusal, never a crash.
#include <nlohmann/json.hpp>

#include "FuzzTarget.h"
#include "harness/config/ExperimentConfig.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace rgbdbench::harness;
    return rgbdbench::fuzz::RunParser(data, size, [](const std::string& text) {
        const nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
        if (document.is_discarded()) return;
        ParseExperimentConfig(document, "/fuzz/config.json");
    });
}
