#include "harness/results/PtbSubmission.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <vector>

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
        else std::snprintf(line, sizeof line, "NaN,NaN,NaN,NaN\n");
        text += line;
    }
    return text;
}

int WritePtbSubmissions(const std::filesystem::path& run_folder,
                        const std::filesystem::path& folder) {
    namespace fs = std::filesystem;
    const ResultStore store(run_folder);
    const RunManifest manifest = store.ReadManifest();
    std::set<fs::path> written;
    for (const auto& variant : manifest.variants) {
        for (const auto& sequence : manifest.sequences) {
            const auto job = store.ReadSlot(manifest, variant, sequence);
            if (!job || !job->ok) continue;
            const fs::path file =
                folder / variant.id / (SequenceLabel(sequence, manifest) + ".txt");
            WriteFileAtomically(file, FormatPtbSubmission(job->boxes));
            written.insert(file.lexically_normal());
        }
    }
    // A submission file from an earlier report (a variant, sequence or job that is gone or
    // failed now) would be uploaded with the rest: remove it, and folders left empty.
    std::vector<fs::path> stale, folders;
    if (fs::is_directory(folder))
        for (const auto& entry : fs::recursive_directory_iterator(folder)) {
            if (entry.is_directory()) folders.push_back(entry.path());
            else if (entry.path().extension() == ".txt" &&
                     written.count(entry.path().lexically_normal()) == 0)
                stale.push_back(entry.path());
        }
    for (const auto& file : stale) fs::remove(file);
    std::sort(folders.rbegin(), folders.rend());  // deepest first
    for (const auto& dir : folders)
        if (fs::is_empty(dir)) fs::remove(dir);
    return static_cast<int>(written.size());
}

}  // namespace rgbdbench::harness
