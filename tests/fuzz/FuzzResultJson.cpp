// Our job result files and run manifests (JobResultFromJson, RunManifestFromJson).
#include <nlohmann/json.hpp>

#include "FuzzTarget.h"
#include "harness/common/JsonFile.h"
#include "harness/results/JobResult.h"
#include "harness/results/RunManifest.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace rgbdbench::harness;
    return rgbdbench::fuzz::RunParser(data, size, [](const std::string& text) {
        // As the harness reads every JSON file: duplicate keys refused with their path.
        const nlohmann::json document = ParseJsonText(text, "job.json");
        try {
            const JobResult job = JobResultFromJson(document, "job.json");
            if (job.confidence.size() != job.boxes.size() || job.time_s.size() != job.boxes.size())
                __builtin_trap();
        } catch (const Error&) {
        }
        RunManifestFromJson(document, "manifest.json");
    });
}
