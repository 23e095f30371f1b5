#include "harness/eval/VotResults.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "harness/common/Error.h"
#include "harness/dataset/VotRegion.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;

namespace {

std::string ReadAll(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(file.string() + ": cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::optional<fs::path> TrajectoryIn(const fs::path& folder, const std::string& sequence) {
    for (const char* extension : {".bin", ".txt"}) {
        const fs::path file = folder / sequence / (sequence + "_001" + extension);
        if (fs::is_regular_file(file)) return file;
    }
    return std::nullopt;
}

// vot/region/io.py write_trajectory_binary: little-endian "<hI" (version 1, length), then per
// region a type byte: 0 special (uint32 code), 1 rectangle (4 float32), 2 polygon (uint16 n,
// 2n float32), 3 mask (int16 x, int16 y, uint16 w, uint16 h, uint16 n, n uint16 runs),
// 4 point (2 float32).
class BinaryReader {
public:
    BinaryReader(std::string bytes, std::string file)
        : bytes_(std::move(bytes)), file_(std::move(file)) {}

    template <typename T>
    T Read() {
        if (offset_ + sizeof(T) > bytes_.size())
            throw Error(file_ + ": truncated at byte " + std::to_string(offset_));
        T value;
        std::memcpy(&value, bytes_.data() + offset_, sizeof(T));  // the host is little-endian
        offset_ += sizeof(T);
        return value;
    }
    std::string Where() const { return file_ + ": byte " + std::to_string(offset_); }
    bool AtEnd() const { return offset_ == bytes_.size(); }

private:
    std::string bytes_, file_;
    size_t offset_ = 0;
};

std::vector<VotRegion> ReadBinaryTrajectory(const fs::path& file) {
    static_assert(sizeof(float) == 4, "float32 expected");
    BinaryReader in(ReadAll(file), file.string());
    if (in.Read<std::int16_t>() != 1)
        throw Error(file.string() + ": not a VOT binary trajectory (version 1)");
    const std::uint32_t length = in.Read<std::uint32_t>();
    std::vector<VotRegion> regions;
    for (std::uint32_t i = 0; i < length; ++i) {
        const std::string where = in.Where() + " (frame " + std::to_string(i + 1) + ")";
        VotRegion region;
        switch (in.Read<std::uint8_t>()) {
            case 0:
                region.kind = VotRegion::Kind::kSpecial;
                region.code = static_cast<int>(in.Read<std::uint32_t>());
                break;
            case 1: {
                region.kind = VotRegion::Kind::kRectangle;
                double v[4];
                for (double& x : v) x = in.Read<float>();
                const bool finite = std::isfinite(v[0]) && std::isfinite(v[1]) &&
                                    std::isfinite(v[2]) && std::isfinite(v[3]);
                if (finite && v[2] > 0 && v[3] > 0)
                    region.box = metrics::Box{v[0], v[1], v[2], v[3]};
                break;
            }
            case 2: {
                region.kind = VotRegion::Kind::kPolygon;
                std::vector<double> coordinates(2u * in.Read<std::uint16_t>());
                for (double& x : coordinates) x = in.Read<float>();
                region.box = VotPolygonBounds(coordinates);
                break;
            }
            case 3: {
                region.kind = VotRegion::Kind::kMask;
                const long long x0 = in.Read<std::int16_t>(), y0 = in.Read<std::int16_t>();
                const long long w = in.Read<std::uint16_t>(), h = in.Read<std::uint16_t>();
                std::vector<long long> runs(in.Read<std::uint16_t>());
                for (long long& run : runs) run = in.Read<std::uint16_t>();
                region.box = VotMaskBounds(x0, y0, w, h, runs, where);
                break;
            }
            case 4: throw Error(where + ": a point is not a region");
            default: throw Error(where + ": unknown region type");
        }
        regions.push_back(region);
    }
    if (!in.AtEnd())
        throw Error(in.Where() + ": bytes after the last of " + std::to_string(length) +
                    " regions");
    return regions;
}

std::vector<VotRegion> ReadTextTrajectory(const fs::path& file) {
    std::istringstream in(ReadAll(file));
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line)) lines.push_back(line);
    while (!lines.empty() && lines.back().find_first_not_of(" \t\r") == std::string::npos)
        lines.pop_back();
    std::vector<VotRegion> regions;
    for (size_t i = 0; i < lines.size(); ++i)
        regions.push_back(ParseVotRegion(lines[i], file.string() + ":" + std::to_string(i + 1)));
    return regions;
}

// <seq>_001_confidence.value: one line per frame, a number or empty (none: 0, as the toolkit's
// properties(i).get('confidence', 0)).
std::vector<double> ReadConfidence(const fs::path& file, size_t frames) {
    std::istringstream in(ReadAll(file));
    std::vector<double> values;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        const size_t begin = line.find_first_not_of(" \t\r");
        if (begin == std::string::npos) {
            values.push_back(0.0);
            continue;
        }
        const std::string text = line.substr(begin, line.find_last_not_of(" \t\r") - begin + 1);
        errno = 0;
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (*end != '\0' || errno == ERANGE)
            throw Error(file.string() + ":" + std::to_string(number) + ": not a number: '" + text +
                        "'");
        values.push_back(value);
    }
    // write_trajectory writes one line per frame, the last one ending in a newline.
    if (values.size() != frames)
        throw Error(file.string() + ": " + std::to_string(values.size()) +
                    " confidence values for a trajectory of " + std::to_string(frames) + " frames");
    return values;
}

}  // namespace

std::optional<fs::path> FindVotTrajectory(const fs::path& tracker_folder,
                                          const std::string& sequence,
                                          const std::string& experiment) {
    if (!experiment.empty()) return TrajectoryIn(tracker_folder / experiment, sequence);
    if (auto direct = TrajectoryIn(tracker_folder, sequence)) return direct;
    std::vector<fs::path> found;
    if (fs::is_directory(tracker_folder))
        for (const auto& entry : fs::directory_iterator(tracker_folder))
            if (entry.is_directory())
                if (auto file = TrajectoryIn(entry.path(), sequence)) found.push_back(*file);
    if (found.size() > 1) {
        std::string list;
        for (const auto& f : found)
            list += (list.empty() ? "" : ", ") + f.parent_path().parent_path().filename().string();
        throw Error(tracker_folder.string() + ": results for '" + sequence +
                    "' in several VOT experiments (" + list +
                    "): choose one with --vot-experiment");
    }
    if (found.empty()) return std::nullopt;
    return found.front();
}

VotTrajectory ReadVotTrajectory(const fs::path& file, const metrics::Box& initial_box) {
    const std::vector<VotRegion> regions =
        file.extension() == ".bin" ? ReadBinaryTrajectory(file) : ReadTextTrajectory(file);
    if (regions.empty()) throw Error(file.string() + ": empty trajectory");
    VotTrajectory trajectory;
    const std::string stem = file.stem().string();  // <seq>_001
    const std::string prefix = stem.substr(0, stem.size() - 3);
    const fs::path confidence_file = file.parent_path() / (stem + "_confidence.value");
    trajectory.confidence = fs::is_regular_file(confidence_file)
                                ? ReadConfidence(confidence_file, regions.size())
                                : std::vector<double>(regions.size(), 0.0);
    for (size_t i = 0; i < regions.size(); ++i) {
        const VotRegion& region = regions[i];
        if (i == 0 && region.kind == VotRegion::Kind::kSpecial && region.code == 1) {
            trajectory.boxes.emplace_back(initial_box);
            trajectory.confidence[0] = 1.0;
        } else {
            trajectory.boxes.push_back(region.box);
        }
    }
    for (int r = 2; r < 1000; ++r) {
        char suffix[8];
        std::snprintf(suffix, sizeof suffix, "%03d", r);
        const fs::path base = file.parent_path() / (prefix + suffix);
        if (!fs::exists(base.string() + ".txt") && !fs::exists(base.string() + ".bin")) break;
        trajectory.repetitions = r;
    }
    return trajectory;
}

}  // namespace rgbdbench::harness
