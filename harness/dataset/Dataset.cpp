#include "harness/dataset/Dataset.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "harness/common/Error.h"
#include "harness/common/JsonFile.h"
#include "harness/dataset/ImageHeader.h"
#include "harness/dataset/PtbDataset.h"
#include "harness/dataset/StcDataset.h"
#include "harness/dataset/VotDataset.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;

const char* DatasetLayoutName(DatasetLayout layout) {
    switch (layout) {
        case DatasetLayout::kAuto: return "auto";
        case DatasetLayout::kPtb: return "ptb";
        case DatasetLayout::kStc: return "stc";
        case DatasetLayout::kVot: return "vot";
    }
    return "?";
}

namespace {

DatasetLayout LayoutOf(const fs::path& folder) {
    if (IsPtbSequence(folder)) return DatasetLayout::kPtb;
    if (IsStcSequence(folder)) return DatasetLayout::kStc;
    if (IsVotSequence(folder)) return DatasetLayout::kVot;
    return DatasetLayout::kAuto;
}

// Why a folder is not a sequence of any layout, naming what it lacks.
std::string WhyNotASequence(const fs::path& folder) {
    auto has = [&](const char* sub) { return fs::is_directory(folder / sub); };
    if (has("RGB") && !has("Depth")) return "has RGB/ but no Depth/";
    if (has("Depth") && !has("RGB")) return "has Depth/ but no RGB/";
    for (const char* sub : {"rgb", "depth", "corrected_depth"})
        if (has(sub)) return "has " + std::string(sub) + "/ but no frames.json";
    return "neither frames.json (PTB) nor RGB/ and Depth/ (STC)";
}

Sequence LoadSequence(const fs::path& folder, DatasetLayout layout, const DatasetOptions& options) {
    Sequence sequence = layout == DatasetLayout::kPtb   ? LoadPtbSequence(folder, options)
                        : layout == DatasetLayout::kStc ? LoadStcSequence(folder, options)
                                                        : LoadVotSequence(folder, options);
    if (!sequence.image_size.Known())
        sequence.image_size = ReadImageSize(sequence.frames.front().rgb);
    return sequence;
}

std::map<std::string, std::vector<std::string>> ReadCategories(const fs::path& file) {
    const nlohmann::json doc = ReadJsonFile(file, "categories file");
    if (!doc.is_object())
        throw Error(file.string() + ": expected {\"<sequence>\": [\"<category>\", ...], ...}");
    std::map<std::string, std::vector<std::string>> categories;
    for (const auto& [sequence, list] : doc.items()) {
        if (!list.is_array())
            throw Error(file.string() + ": /" + sequence + " must be an array of strings");
        for (size_t i = 0; i < list.size(); ++i) {
            if (!list[i].is_string())
                throw Error(file.string() + ": /" + sequence + "/" + std::to_string(i) +
                            " must be a string");
            categories[sequence].push_back(list[i].get<std::string>());
        }
    }
    return categories;
}

}  // namespace

std::string DescribeSkippedFolders(const std::string& dataset,
                                   const std::vector<SkippedFolder>& skipped) {
    std::string text = dataset + ": skipped " + std::to_string(skipped.size()) + " folder" +
                       (skipped.size() == 1 ? "" : "s") + " that " +
                       (skipped.size() == 1 ? "is" : "are") + " no sequence:";
    for (size_t i = 0; i < skipped.size(); ++i)
        text += (i ? ", " : " ") + skipped[i].folder.filename().string() + " (" +
                skipped[i].reason + ")";
    return text;
}

std::vector<Sequence> LoadDataset(const DatasetOptions& options,
                                  std::vector<SkippedFolder>* skipped) {
    const fs::path& root = options.path;
    if (!fs::is_directory(root)) throw Error(root.string() + ": dataset folder does not exist");

    // One sequence, or a folder of sequences?
    std::vector<std::pair<fs::path, DatasetLayout>> folders;
    const DatasetLayout own = LayoutOf(root);
    if (own != DatasetLayout::kAuto) {
        folders.emplace_back(root, own);
    } else if (const auto listed = ReadVotSequenceList(root)) {
        // A VOT dataset: list.txt names its sequences, other folders are not part of it.
        for (const std::string& name : *listed) {
            if (!IsVotSequence(root / name))
                throw Error((root / "list.txt").string() + ": '" + name +
                            "' is not a VOT sequence folder (no `sequence` file, no color/ with "
                            "groundtruth.txt)");
            folders.emplace_back(root / name, DatasetLayout::kVot);
        }
        std::sort(folders.begin(), folders.end());
    } else {
        std::vector<SkippedFolder> not_sequences;
        for (const auto& entry : fs::directory_iterator(root)) {
            if (!entry.is_directory()) continue;
            const DatasetLayout layout = LayoutOf(entry.path());
            if (layout != DatasetLayout::kAuto) folders.emplace_back(entry.path(), layout);
            else if (entry.path().filename().string().rfind('.', 0) != 0)
                not_sequences.push_back({entry.path(), WhyNotASequence(entry.path())});
        }
        std::sort(folders.begin(), folders.end());
        std::sort(
            not_sequences.begin(), not_sequences.end(),
            [](const SkippedFolder& a, const SkippedFolder& b) { return a.folder < b.folder; });
        if (skipped) *skipped = std::move(not_sequences);
    }
    if (folders.empty())
        throw Error(root.string() +
                    ": no sequences found (expected PTB folders with frames.json, STC folders "
                    "with RGB/ and Depth/, VOT folders with a `sequence` file or color/ and "
                    "groundtruth.txt, or one such folder)");
    if (options.layout != DatasetLayout::kAuto) {
        for (const auto& [folder, layout] : folders)
            if (layout != options.layout)
                throw Error(folder.string() + ": looks like a " + DatasetLayoutName(layout) +
                            " sequence but the config says layout '" +
                            DatasetLayoutName(options.layout) + "'");
    }

    if (!options.sequences.empty()) {
        std::set<std::string> present;
        for (const auto& f : folders) present.insert(f.first.filename().string());
        for (const auto& wanted : options.sequences)
            if (!present.count(wanted))
                throw Error(root.string() + ": selected sequence '" + wanted + "' not found");
    }

    fs::path categories_file = options.categories_file;
    if (categories_file.empty()) {
        for (const char* name : {"categories.json", "attributes.json"})
            if (fs::is_regular_file(root / name)) categories_file = root / name;
    }
    const auto categories = categories_file.empty()
                                ? std::map<std::string, std::vector<std::string>>{}
                                : ReadCategories(categories_file);

    std::vector<Sequence> sequences;
    for (const auto& [folder, layout] : folders) {
        const std::string name = folder.filename().string();
        if (!options.sequences.empty() &&
            std::find(options.sequences.begin(), options.sequences.end(), name) ==
                options.sequences.end())
            continue;
        Sequence sequence = LoadSequence(folder, layout, options);
        if (auto it = categories.find(sequence.name); it != categories.end())
            sequence.categories = it->second;
        if (options.max_frames > 0 && sequence.FrameCount() > options.max_frames) {
            sequence.frames.resize(static_cast<size_t>(options.max_frames));
            if (sequence.HasGroundTruth())
                sequence.ground_truth.resize(static_cast<size_t>(options.max_frames));
            for (auto& [tag, flags] : sequence.frame_tags)
                flags.resize(static_cast<size_t>(options.max_frames));
        }
        sequences.push_back(std::move(sequence));
    }
    return sequences;
}

}  // namespace rgbdbench::harness
