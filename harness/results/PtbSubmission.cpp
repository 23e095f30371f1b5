#include "harness/results/PtbSubmission.h"

#include <cstdio>

#include "harness/common/AtomicFile.h"
#include "harness/results/ResultStore.h"

namespace rgbdbench::harness {

std::string FormatPtbSubmission(const std::vector<metrics::MaybeBox>& boxes) {
    std::string text;
    char line[160];
    for (const auto& box : boxes) {
        if (box)
            std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f\n", box->x, box->y,
                          box->x + box->w, box->y + box->h);
        else
            std::snprintf(line, sizeof line, "NaN,NaN,NaN,NaN\n");
        text += line;
    }
    return text;
}

int WritePtbSubmissions(const std::filesystem::path& run_folder,
                        const std::filesystem::path& folder) {
    const ResultStore store(run_folder);
    const RunManifest manifest = store.ReadManifest();
    int written = 0;
    for (const auto& variant : manifest.variants) {
        for (const auto& sequence : manifest.sequences) {
            const auto job = store.ReadJob(store.JobPath(variant.id, sequence.dataset, sequence.name));
            if (!job || !job->ok) continue;
            WriteFileAtomically(folder / variant.id / (SequenceLabel(sequence, manifest) + ".txt"),
                                FormatPtbSubmission(job->boxes));
            ++written;
        }
    }
    return written;
}

}  // namespace rgbdbench::harness
