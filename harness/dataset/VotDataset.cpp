#include "harness/dataset/VotDataset.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "harness/common/Error.h"
#include "harness/common/Text.h"
#include "harness/dataset/ImageHeader.h"
#include "harness/dataset/VotRegion.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> ReadLines(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(file.string() + ": cannot open");
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line)) lines.push_back(line);
    return lines;
}

// A `sequence` file: key -> (value, line number). Lines are key=value (spaces around '='
// allowed); blank lines and lines starting with '#' are skipped.
struct Properties {
    fs::path file;
    std::map<std::string, std::pair<std::string, int>> values;

    const std::string* Find(const std::string& key) const {
        const auto it = values.find(key);
        return it == values.end() ? nullptr : &it->second.first;
    }
    std::string Where(const std::string& key) const {
        const auto it = values.find(key);
        return file.string() + (it == values.end() ? "" : ":" + std::to_string(it->second.second));
    }
};

Properties ReadProperties(const fs::path& file) {
    Properties properties;
    properties.file = file;
    if (!fs::exists(file)) return properties;
    const std::vector<std::string> lines = ReadLines(file);
    for (size_t i = 0; i < lines.size(); ++i) {
        const std::string line = TrimWhitespace(lines[i]);
        const std::string where = file.string() + ":" + std::to_string(i + 1);
        if (line.empty() || line[0] == '#') continue;
        const size_t equals = line.find('=');
        const std::string key =
            TrimWhitespace(line.substr(0, equals == std::string::npos ? 0 : equals));
        const bool valid_key =
            !key.empty() && std::all_of(key.begin(), key.end(), [](unsigned char c) {
                return std::isalnum(c) || c == '_' || c == '-' || c == '.';
            });
        if (equals == std::string::npos || !valid_key)
            throw Error(where + ": expected key=value, found '" + line + "'");
        properties.values[key] = {TrimWhitespace(line.substr(equals + 1)), static_cast<int>(i + 1)};
    }
    return properties;
}

int PositiveInteger(const Properties& properties, const std::string& key) {
    const std::string& text = *properties.Find(key);
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || value < 1 || value > 100000000)
        throw Error(properties.Where(key) + ": " + key + " must be a positive integer, found '" +
                    text + "'");
    return static_cast<int>(value);
}

// A channel: folder + file pattern with one integer conversion.
struct Channel {
    fs::path folder;
    std::string pattern;
    std::string where;  // for messages: the key's file:line, or the sequence folder

    fs::path Frame(long number) const {
        return folder / ExpandFramePattern(pattern, number, where);
    }
};

Channel ChannelFromKey(const Properties& properties, const fs::path& sequence_folder,
                       const std::string& key) {
    std::string value = *properties.Find(key);
    std::replace(value.begin(), value.end(), '\\', '/');  // the toolkit's localize_path
    fs::path path = sequence_folder / value;
    if (path.extension().empty()) path /= "%08d.jpg";
    const std::string extension = path.extension().string();
    if (extension != ".jpg" && extension != ".png")
        throw Error(properties.Where(key) + ": " + key + " = '" + *properties.Find(key) +
                    "': the VOT toolkit reads .jpg and .png frames only");
    Channel channel{path.parent_path(), path.filename().string(), properties.Where(key)};
    ExpandFramePattern(channel.pattern, 1, channel.where);  // checks the pattern now
    return channel;
}

// DepthTrack's own release: no `sequence` file; color/%08d.jpg (or .png when frame 1 is a PNG).
Channel DefaultColorChannel(const fs::path& folder) {
    const bool png = !fs::exists(folder / "color" / "00000001.jpg") &&
                     fs::exists(folder / "color" / "00000001.png");
    return Channel{folder / "color", png ? "%08d.png" : "%08d.jpg", folder.string()};
}

std::vector<fs::path> ChannelFrames(const Channel& channel, std::optional<int> length,
                                    const std::string& name) {
    std::vector<fs::path> frames;
    if (length) {
        for (long i = 1; i <= *length; ++i) {
            fs::path file = channel.Frame(i);
            if (!fs::is_regular_file(file))
                throw Error(file.string() + ": missing (" + name + " frame " + std::to_string(i) +
                            " of " + std::to_string(*length) + ")");
            frames.push_back(std::move(file));
        }
    } else {
        for (long i = 1;; ++i) {
            fs::path file = channel.Frame(i);
            if (!fs::is_regular_file(file)) break;
            frames.push_back(std::move(file));
        }
        if (frames.empty())
            throw Error(channel.Frame(1).string() + ": missing (no " + name + " frames)");
    }
    return frames;
}

Intrinsics IntrinsicsFromKey(const Properties& properties) {
    std::istringstream in(*properties.Find("intrinsics"));
    Intrinsics k;
    char c1 = 0, c2 = 0, c3 = 0;
    in >> k.fx >> c1 >> k.fy >> c2 >> k.cx >> c3 >> k.cy;
    if (!in || c1 != ',' || c2 != ',' || c3 != ',' || !(k.fx > 0) || !(k.fy > 0) ||
        !(in >> std::ws).eof())
        throw Error(properties.Where("intrinsics") +
                    ": intrinsics must be fx,fy,cx,cy with positive focal lengths, found '" +
                    *properties.Find("intrinsics") + "'");
    return k;
}

void AttachVotGroundTruth(Sequence& sequence, const fs::path& file) {
    if (!fs::is_regular_file(file))
        throw Error(file.string() + ": missing (a VOT sequence needs its ground truth: the first "
                                    "region initialises the tracker)");
    const std::vector<std::string> lines = ReadLines(file);
    size_t count = lines.size();
    while (count > 0 && TrimWhitespace(lines[count - 1]).empty()) --count;  // trailing blank lines
    const size_t frames = sequence.frames.size();
    if (count > frames)
        throw Error(file.string() + ": " + std::to_string(count) +
                    " regions but the sequence has " + std::to_string(frames) + " frames");
    for (size_t i = 0; i < count; ++i)
        sequence.ground_truth.push_back(
            ParseVotRegion(lines[i], file.string() + ":" + std::to_string(i + 1)).box);
    if (count < frames) {
        sequence.ground_truth.resize(frames);  // absent, as the toolkit's Special(UNKNOWN)
        sequence.ground_truth_note = file.filename().string() + " of " + sequence.name + " has " +
                                     std::to_string(count) + " regions for " +
                                     std::to_string(frames) +
                                     " frames: the rest count as target absent, as in the VOT "
                                     "toolkit";
    }
    sequence.ground_truth_file = file;
    if (sequence.ground_truth.empty() || !sequence.ground_truth.front())
        throw Error(file.string() +
                    ":1: the first region (the initialisation) is empty or missing");
    sequence.init_box = *sequence.ground_truth.front();
}

void AttachTags(Sequence& sequence, const fs::path& folder) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string extension = entry.path().extension().string();
        if (entry.is_regular_file() && (extension == ".tag" || extension == ".label"))
            files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    const size_t frames = sequence.frames.size();
    std::set<std::string> categories;
    for (const fs::path& file : files) {
        const std::string name = file.stem().string();
        std::vector<bool> flags(frames, false);
        const std::vector<std::string> lines = ReadLines(file);
        for (size_t i = 0; i < lines.size(); ++i) {
            const std::string value = TrimWhitespace(lines[i]);
            if (value != "0" && value != "1" && !value.empty())
                throw Error(file.string() + ":" + std::to_string(i + 1) +
                            ": a tag line must be 0 or 1, found '" + value + "'");
            if (i < frames) flags[i] = value == "1";  // longer files: the toolkit drops the rest
        }
        if (sequence.frame_tags.count(name))
            throw Error(file.string() + ": tag '" + name +
                        "' is given by both a .tag and a .label file");
        if (std::find(flags.begin(), flags.end(), true) != flags.end()) categories.insert(name);
        sequence.frame_tags[name] = std::move(flags);
    }
    sequence.categories.assign(categories.begin(), categories.end());
}

}  // namespace

bool IsVotSequence(const fs::path& folder) {
    return fs::is_regular_file(folder / "sequence") ||
           (fs::is_directory(folder / "color") && fs::is_regular_file(folder / "groundtruth.txt"));
}

std::optional<std::vector<std::string>> ReadVotSequenceList(const fs::path& root) {
    const fs::path file = root / "list.txt";
    if (!fs::is_regular_file(file)) return std::nullopt;
    std::vector<std::string> names;
    const std::vector<std::string> lines = ReadLines(file);
    for (size_t i = 0; i < lines.size(); ++i) {
        const std::string name = TrimWhitespace(lines[i]);
        if (name.empty()) continue;
        const std::string where = file.string() + ":" + std::to_string(i + 1);
        if (std::find(names.begin(), names.end(), name) != names.end())
            throw Error(where + ": sequence '" + name + "' is listed twice");
        if (!fs::is_directory(root / name))
            throw Error(where + ": sequence folder '" + name + "' does not exist");
        names.push_back(name);
    }
    return names;
}

std::string ExpandFramePattern(const std::string& pattern, long frame, const std::string& where) {
    std::string out;
    int conversions = 0;
    for (size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            out += pattern[i];
            continue;
        }
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            out += '%';
            ++i;
            continue;
        }
        size_t j = i + 1;
        const bool zero_pad = j < pattern.size() && pattern[j] == '0';
        size_t width = 0;
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])))
            width = width * 10 + static_cast<size_t>(pattern[j++] - '0');
        if (j >= pattern.size() || pattern[j] != 'd' || width > 32)
            throw Error(where + ": frame pattern '" + pattern +
                        "' must hold one %d-style number (%d, %08d, ...)");
        std::string number = std::to_string(frame);
        if (number.size() < width) number.insert(0, width - number.size(), zero_pad ? '0' : ' ');
        out += number;
        ++conversions;
        i = j;
    }
    if (conversions != 1)
        throw Error(where + ": frame pattern '" + pattern +
                    "' must hold exactly one %d-style "
                    "number, found " +
                    std::to_string(conversions));
    return out;
}

Sequence LoadVotSequence(const fs::path& folder, const DatasetOptions& options) {
    Sequence sequence;
    sequence.name = folder.filename().string();
    if (sequence.name.empty()) sequence.name = folder.parent_path().filename().string();
    sequence.dataset = "vot";
    sequence.root = folder;
    sequence.depth_encoding = DepthEncoding::kMillimetres;

    if (!fs::is_regular_file(folder / "sequence") && !fs::is_directory(folder / "color"))
        throw Error(folder.string() +
                    ": not a VOT sequence (no `sequence` file, no color/ folder)");
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string file = entry.path().filename().string();
        if (file.rfind("groundtruth_", 0) == 0 && entry.path().extension() == ".txt")
            throw Error(entry.path().string() +
                        ": multi-object sequences (groundtruth_<object>.txt) are not supported");
    }
    const Properties properties = ReadProperties(folder / "sequence");
    const bool has_file = fs::is_regular_file(properties.file);

    std::optional<Channel> color, depth;
    if (properties.Find("channels.color"))
        color = ChannelFromKey(properties, folder, "channels.color");
    if (properties.Find("channels.depth"))
        depth = ChannelFromKey(properties, folder, "channels.depth");
    if (!color && !depth) {  // the toolkit's default channel; DepthTrack's depth folder
        color = DefaultColorChannel(folder);
        if (!has_file && fs::is_directory(folder / "depth"))
            depth = Channel{folder / "depth", "%08d.png", folder.string()};
    }
    if (!color)
        throw Error(properties.Where("channels.depth") +
                    ": a depth channel without channels.color (a depth-only sequence) is not "
                    "supported");

    std::optional<int> length;
    if (properties.Find("length")) length = PositiveInteger(properties, "length");
    const std::vector<fs::path> rgb = ChannelFrames(*color, length, "colour");
    std::vector<fs::path> depth_frames;
    if (depth) {
        depth_frames =
            ChannelFrames(*depth, length ? length : std::optional<int>(rgb.size()), "depth");
        if (!length && fs::is_regular_file(depth->Frame(static_cast<long>(rgb.size()) + 1)))
            throw Error(depth->Frame(static_cast<long>(rgb.size()) + 1).string() +
                        ": the depth channel has more frames than the colour channel (" +
                        std::to_string(rgb.size()) + ")");
    }
    for (size_t i = 0; i < rgb.size(); ++i)
        sequence.frames.push_back({rgb[i], depth ? depth_frames[i] : fs::path()});

    const std::string* gt_name = properties.Find("groundtruth");
    AttachVotGroundTruth(sequence, folder / (gt_name ? *gt_name : "groundtruth.txt"));
    AttachTags(sequence, folder);

    sequence.intrinsics = options.intrinsics              ? *options.intrinsics
                          : properties.Find("intrinsics") ? IntrinsicsFromKey(properties)
                                                          : kDefaultIntrinsics;
    if (properties.Find("width") && properties.Find("height")) {
        sequence.image_size = {PositiveInteger(properties, "width"),
                               PositiveInteger(properties, "height")};
    } else {
        sequence.image_size = ReadImageSize(sequence.frames.front().rgb);
    }
    return sequence;
}

}  // namespace rgbdbench::harness
