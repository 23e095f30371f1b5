#include "harness/dataset/PtbDataset.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/common/Error.h"
#include "harness/common/JsonFile.h"
#include "harness/dataset/BoxFile.h"
#include "harness/dataset/GroundTruth.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;
using nlohmann::json;

bool IsPtbSequence(const fs::path& folder) { return fs::is_regular_file(folder / "frames.json"); }

namespace {

const json& RequireKey(const json& doc, const char* key, const std::string& file) {
    if (!doc.contains(key)) throw Error(file + ": missing key '" + key + "'");
    return doc[key];
}

std::vector<long long> ReadIntegerArray(const json& doc, const char* key, const std::string& file,
                                        size_t needed) {
    const json& array = RequireKey(doc, key, file);
    if (!array.is_array()) throw Error(file + ": '" + key + "' is not an array");
    if (array.size() < needed)
        throw Error(file + ": '" + key + "' has " + std::to_string(array.size()) +
                    " entries but length is " + std::to_string(needed));
    std::vector<long long> values;
    values.reserve(needed);
    for (size_t i = 0; i < needed; ++i) {
        if (!array[i].is_number_integer())
            throw Error(file + ": " + key + "[" + std::to_string(i) + "] is not an integer");
        values.push_back(array[i].get<long long>());
    }
    return values;
}

Intrinsics ReadIntrinsics(const json& doc, const std::string& file) {
    const json& k = RequireKey(doc, "K", file);
    auto at = [&](int r, int c) -> double {
        if (!k.is_array() || k.size() != 3 || !k[r].is_array() || k[r].size() != 3 ||
            !k[r][c].is_number())
            throw Error(file + ": 'K' must be a 3x3 array of numbers");
        return k[r][c].get<double>();
    };
    Intrinsics intrinsics{at(0, 0), at(1, 1), at(0, 2), at(1, 2)};
    if (!(intrinsics.fx > 0) || !(intrinsics.fy > 0))
        throw Error(file + ": 'K' has non-positive focal lengths");
    return intrinsics;
}

}  // namespace

PtbFrameList ParsePtbFramesJson(const std::string& text, const std::string& where) {
    const json doc = ParseJsonText(text, where);
    if (!doc.is_object()) throw Error(where + ": expected a JSON object");
    const json& length_value = RequireKey(doc, "length", where);
    if (!length_value.is_number_integer() || length_value.get<long long>() < 1 ||
        length_value.get<long long>() > 10000000)
        throw Error(where + ": 'length' must be a positive integer (at most 10^7)");
    const size_t length = length_value.get<size_t>();
    PtbFrameList list;
    list.image_timestamp = ReadIntegerArray(doc, "imageTimestamp", where, length);
    list.image_id = ReadIntegerArray(doc, "imageFrameID", where, length);
    list.depth_timestamp = ReadIntegerArray(doc, "depthTimestamp", where, length);
    list.depth_id = ReadIntegerArray(doc, "depthFrameID", where, length);
    list.intrinsics = ReadIntrinsics(doc, where);
    return list;
}

Sequence LoadPtbSequence(const fs::path& folder, const DatasetOptions& options) {
    Sequence sequence;
    sequence.name = folder.filename().string();
    if (sequence.name.empty()) sequence.name = folder.parent_path().filename().string();
    sequence.dataset = "ptb";
    sequence.root = folder;

    const fs::path frames_file = folder / "frames.json";
    std::ifstream in(frames_file, std::ios::binary);
    if (!in) throw Error(frames_file.string() + ": cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    const PtbFrameList list = ParsePtbFramesJson(text.str(), frames_file.string());
    const size_t length = list.image_id.size();
    sequence.intrinsics = options.intrinsics ? *options.intrinsics : list.intrinsics;

    fs::path depth_folder;
    switch (options.depth) {
        case DepthSource::kAuto:
            depth_folder = fs::is_directory(folder / "corrected_depth") ? folder / "corrected_depth"
                                                                        : folder / "depth";
            break;
        case DepthSource::kRaw: depth_folder = folder / "depth"; break;
        case DepthSource::kCorrected: depth_folder = folder / "corrected_depth"; break;
    }
    if (!fs::is_directory(depth_folder))
        throw Error(depth_folder.string() + ": depth folder missing");
    sequence.depth_encoding = depth_folder.filename() == "corrected_depth"
                                  ? DepthEncoding::kMillimetres
                                  : DepthEncoding::kPtbBitRotated;

    // Frame i pairs the files named by entry i; never the directory order.
    sequence.frames.resize(length);
    for (size_t i = 0; i < length; ++i) {
        FramePaths& paths = sequence.frames[i];
        paths.rgb = folder / "rgb" /
                    ("r-" + std::to_string(list.image_timestamp[i]) + "-" +
                     std::to_string(list.image_id[i]) + ".png");
        paths.depth = depth_folder / ("d-" + std::to_string(list.depth_timestamp[i]) + "-" +
                                      std::to_string(list.depth_id[i]) + ".png");
        for (const fs::path* p : {&paths.rgb, &paths.depth})
            if (!fs::is_regular_file(*p))
                throw Error(p->string() + ": missing (frame " + std::to_string(i + 1) +
                            " of frames.json)");
    }

    AttachGroundTruth(sequence, {folder / (sequence.name + ".txt")}, options);

    const fs::path init_file = folder / "init.txt";
    if (fs::exists(init_file)) {
        std::ifstream init_in(init_file);
        std::string line;
        std::getline(init_in, line);
        const metrics::MaybeBox box = ParseBoxLine(line, {}, init_file.string() + ":1");
        if (!box) throw Error(init_file.string() + ":1: the initial box cannot be NaN");
        sequence.init_box = *box;
    } else if (sequence.HasGroundTruth() && sequence.ground_truth.front()) {
        sequence.init_box = *sequence.ground_truth.front();
    } else {
        throw Error(init_file.string() + ": missing, and no ground truth for frame 1");
    }
    return sequence;
}

}  // namespace rgbdbench::harness
