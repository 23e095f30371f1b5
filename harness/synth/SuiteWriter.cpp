#include "harness/synth/SuiteWriter.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "harness/common/AtomicFile.h"
#include "harness/common/Error.h"
#include "harness/synth/Rasterizer.h"

namespace rgbdbench::synth {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kStampFile = "synth.json";

std::mt19937 FrameRng(uint32_t seed, const std::string& name, int frame) {
    uint32_t h = 2166136261u;
    for (char c : name) h = (h ^ static_cast<uint8_t>(c)) * 16777619u;
    std::seed_seq seq{seed, h, static_cast<uint32_t>(frame)};
    return std::mt19937(seq);
}

void WritePng(const fs::path& path, const cv::Mat& image) {
    // Fast compression: the suite is a cache, regenerated in seconds.
    if (!cv::imwrite(path.string(), image,
                     {cv::IMWRITE_PNG_COMPRESSION, 1, cv::IMWRITE_PNG_STRATEGY,
                      cv::IMWRITE_PNG_STRATEGY_RLE}))
        throw harness::Error(path.string() + ": cannot write PNG");
}

std::string Number(double v) {
    std::ostringstream out;
    out << std::setprecision(9) << v;
    return out.str();
}

}  // namespace

json SynthStamp(const std::string& suite, const SynthParams& params) {
    const KinectDepthParams& d = params.depth;
    return {{"generator", "rgbdbench synth"},
            {"version", kSynthGeneratorVersion},
            {"suite", suite},
            {"seed", params.seed},
            {"rgb_noise_sigma", params.rgb_noise_sigma},
            {"visibility_threshold", params.visibility_threshold},
            {"min_visible_px", params.min_visible_px},
            {"depth",
             {{"noise_a_m", d.noise_a_m},
              {"noise_b_m", d.noise_b_m},
              {"noise_z0_m", d.noise_z0_m},
              {"min_range_m", d.min_range_m},
              {"max_range_m", d.max_range_m},
              {"edge_jump_m", d.edge_jump_m},
              {"edge_band_px", d.edge_band_px},
              {"dropout_fraction", d.dropout_fraction}}}};
}

SequenceTruth ComputeTruth(const FrameScene& scene, const RenderedFrame& frame, const Mesh& target,
                           const SynthParams& params) {
    SequenceTruth truth;
    cv::compare(frame.object_id, kTargetId, truth.mask, cv::CMP_EQ);
    const int visible_px = cv::countNonZero(truth.mask);
    const int margin = std::max(scene.camera.width_px, scene.camera.height_px);
    const cv::Mat alone =
        RenderSilhouette(target, TargetCameraFromObject(scene), scene.camera, margin);
    const int alone_px = cv::countNonZero(alone);
    truth.visible_fraction = alone_px > 0 ? static_cast<double>(visible_px) / alone_px : 0.0;
    truth.visible = visible_px >= params.min_visible_px &&
                    truth.visible_fraction >= params.visibility_threshold;
    if (truth.visible) truth.box = cv::boundingRect(truth.mask);
    return truth;
}

void WriteSyntheticSequence(const SequenceScript& script, const fs::path& folder,
                            const SynthParams& params) {
    if (script.frame_count < 1 || !script.target_mesh || !script.frame_at)
        throw harness::Error("synth: sequence '" + script.name + "' is incomplete");
    for (const char* sub : {"rgb", "depth", "mask"}) fs::create_directories(folder / sub);
    json frames = {{"format", "rgbdbench synth v" + std::to_string(kSynthGeneratorVersion)}};
    std::vector<long long> image_ts, image_id, depth_ts, depth_id;
    std::ostringstream gt, poses, visibility;
    FrameScene first_scene;
    for (int i = 0; i < script.frame_count; ++i) {
        const FrameScene scene = script.frame_at(i);
        if (i == 0) first_scene = scene;
        const RenderedFrame frame = RenderScene(scene);
        const SequenceTruth truth = ComputeTruth(scene, frame, *script.target_mesh, params);
        if (i == 0 && !truth.visible)
            throw harness::Error("synth: sequence '" + script.name +
                                 "': the target is not visible in frame 1");
        std::mt19937 rng = FrameRng(params.seed, script.name, i);
        cv::Mat rgb = frame.rgb.clone();
        if (params.rgb_noise_sigma > 0) {
            cv::RNG cv_rng((static_cast<uint64_t>(rng()) << 32) | rng());
            cv::Mat noise(rgb.size(), CV_16SC3);
            cv_rng.fill(noise, cv::RNG::NORMAL, 0.0, params.rgb_noise_sigma);
            cv::Mat wide;
            rgb.convertTo(wide, CV_16SC3);
            wide += noise;
            wide.convertTo(rgb, CV_8UC3);  // saturating
        }
        cv::Mat depth_mm = ApplyKinectDepthModel(frame.depth_m, params.depth, rng);
        for (int y = 0; y < depth_mm.rows; ++y) {  // PTB's bit rotation
            uint16_t* row = depth_mm.ptr<uint16_t>(y);
            for (int x = 0; x < depth_mm.cols; ++x)
                row[x] = static_cast<uint16_t>((row[x] << 3) | (row[x] >> 13));
        }

        // 30 Hz timestamps in microseconds; depth arrives 4 ms after colour, like PTB's pairs.
        const long long ts = 1000000LL + 33333LL * i;
        image_ts.push_back(ts);
        image_id.push_back(i + 1);
        depth_ts.push_back(ts + 4000);
        depth_id.push_back(i + 1);
        cv::Mat bgr;
        cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
        WritePng(
            folder / "rgb" / ("r-" + std::to_string(ts) + "-" + std::to_string(i + 1) + ".png"),
            bgr);
        WritePng(folder / "depth" /
                     ("d-" + std::to_string(ts + 4000) + "-" + std::to_string(i + 1) + ".png"),
                 depth_mm);
        WritePng(folder / "mask" / ("m-" + std::to_string(i + 1) + ".png"), truth.mask);

        if (truth.visible)
            gt << truth.box.x << "," << truth.box.y << "," << truth.box.width << ","
               << truth.box.height << "\n";
        else gt << "NaN,NaN,NaN,NaN\n";
        if (i == 0) {
            std::ostringstream init;
            init << truth.box.x << "," << truth.box.y << "," << truth.box.width << ","
                 << truth.box.height << "\n";
            harness::WriteFileAtomically(folder / "init.txt", init.str());
        }
        const Eigen::Isometry3d pose = TargetCameraFromObject(scene);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c)
                poses << Number(pose.matrix()(r, c)) << (r == 2 && c == 3 ? "\n" : " ");
        visibility << Number(truth.visible_fraction) << "\n";
    }
    const PinholeCamera& k = first_scene.camera;
    frames["K"] = {{k.fx, 0.0, k.cx}, {0.0, k.fy, k.cy}, {0.0, 0.0, 1.0}};
    frames["imageTimestamp"] = image_ts;
    frames["imageFrameID"] = image_id;
    frames["depthTimestamp"] = depth_ts;
    frames["depthFrameID"] = depth_id;
    frames["length"] = script.frame_count;
    harness::WriteFileAtomically(folder / "frames.json", frames.dump(1) + "\n");
    harness::WriteFileAtomically(folder / (script.name + ".txt"), gt.str());
    harness::WriteFileAtomically(folder / "poses.txt", poses.str());
    harness::WriteFileAtomically(folder / "visibility.txt", visibility.str());
}

double SynthesizeSuite(const std::string& suite, const fs::path& out_dir, const SynthParams& params,
                       std::ostream& log) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<SequenceScript> scripts = MakeSuite(suite, params.seed);
    fs::create_directories(out_dir);
    fs::remove(out_dir / kStampFile);
    const int threads =
        std::max(1, std::min<int>(static_cast<int>(scripts.size()),
                                  params.threads > 0
                                      ? params.threads
                                      : static_cast<int>(std::thread::hardware_concurrency())));
    std::atomic<size_t> next{0};
    std::mutex mutex;
    std::string first_error;
    auto work = [&] {
        for (size_t i = next++; i < scripts.size(); i = next++) {
            try {
                WriteSyntheticSequence(scripts[i], out_dir / scripts[i].name, params);
                std::lock_guard<std::mutex> lock(mutex);
                log << "synth: " << scripts[i].name << " (" << scripts[i].frame_count
                    << " frames)\n";
            } catch (const std::exception& e) {
                std::lock_guard<std::mutex> lock(mutex);
                if (first_error.empty()) first_error = e.what();
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    if (!first_error.empty()) throw harness::Error(first_error);

    json categories = json::object(), sequences = json::array();
    for (const SequenceScript& s : scripts) {
        categories[s.name] = s.categories;
        sequences.push_back({{"name", s.name},
                             {"frames", s.frame_count},
                             {"tests", s.tests},
                             {"categories", s.categories}});
    }
    harness::WriteFileAtomically(out_dir / "categories.json", categories.dump(1) + "\n");
    json stamp = SynthStamp(suite, params);
    stamp["sequences"] = sequences;
    harness::WriteFileAtomically(out_dir / kStampFile, stamp.dump(1) + "\n");
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool IsSuiteCurrent(const fs::path& out_dir, const std::string& suite, const SynthParams& params) {
    std::ifstream in(out_dir / kStampFile);
    if (!in) return false;
    json stamp;
    try {
        stamp = json::parse(in);
    } catch (const json::parse_error&) {
        return false;
    }
    if (!stamp.is_object()) return false;
    stamp.erase("sequences");
    if (stamp != SynthStamp(suite, params)) return false;
    for (const SequenceScript& s : MakeSuite(suite, params.seed))
        if (!fs::is_regular_file(out_dir / s.name / "frames.json")) return false;
    return true;
}

namespace {

// An exclusive flock on a file beside the suite, held while checking and rendering: the shards
// of a Slurm array that all find the suite missing would otherwise render it at once, and each
// swap would delete the folder the others are already reading. flock reaches other nodes on
// NFS (as a POSIX lock); where locks are not available the render goes on unlocked, as before.
class RenderLock {
public:
    RenderLock(const fs::path& path, std::ostream& log)
        : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
        while (fd_ >= 0) {
            if (::flock(fd_, LOCK_EX) == 0) {
                held_ = true;
                break;
            }
            if (errno == EINTR) continue;
            log << "synth: cannot lock " << path.string() << " (" << harness::ErrnoText(errno)
                << "); rendering without it\n";
            break;
        }
    }
    ~RenderLock() {
        if (fd_ >= 0) ::close(fd_);  // releases the lock; the file stays (removing it would race)
    }
    // False when the render goes on unlocked (no lock support where the suite lives).
    bool Held() const { return held_; }
    RenderLock(const RenderLock&) = delete;
    RenderLock& operator=(const RenderLock&) = delete;

private:
    int fd_;
    bool held_ = false;
};

// The temporary sibling a render writes into: ".<name>.partial-<pid>".
std::string PartialPrefix(const std::string& name) { return "." + name + ".partial-"; }

// Renders killed before their swap leave their temporary folders behind. While this process
// holds the render lock no other renderer of this suite folder is running, so every one of them
// is stale: remove them (they hold only what a render wrote).
void RemoveStalePartials(const fs::path& parent, const std::string& name, std::ostream& log) {
    const std::string prefix = PartialPrefix(name);
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(parent, ec)) {
        const std::string file = entry.path().filename().string();
        if (file.rfind(prefix, 0) != 0 || !entry.is_directory()) continue;
        const std::string pid = file.substr(prefix.size());
        if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
        std::error_code removed;
        fs::remove_all(entry.path(), removed);
        log << "synth: removed " << entry.path().string() << ", left by an interrupted render"
            << (removed ? " (failed: " + removed.message() + ")" : std::string()) << "\n";
    }
}

// The entries of a suite folder that a render did not write (what re-rendering would delete):
// anything beside synth.json, categories.json and the folders of the sequences its stamp lists,
// and inside those anything beside a sequence's own files (SuiteWriter.h). Left-over temporary
// files of our atomic writes (<file>.tmp.*) count as ours.
std::vector<fs::path> ForeignEntries(const fs::path& out_dir) {
    std::set<std::string> sequences;
    try {
        std::ifstream in(out_dir / kStampFile);
        const json stamp = json::parse(in);
        for (const json& s : stamp.at("sequences"))
            sequences.insert(s.at("name").get<std::string>());
    } catch (const json::exception&) {
        // An unreadable stamp lists no sequence: every sequence folder counts as foreign.
    }
    auto ours_or_temporary = [](const std::string& file, const std::set<std::string>& names) {
        for (const std::string& name : names)
            if (file == name || file.rfind(name + ".tmp.", 0) == 0) return true;
        return false;
    };
    // rgb/r-*.png, depth/d-*.png, mask/m-*.png.
    auto image_prefix = [](const std::string& folder) -> std::string {
        if (folder == "rgb") return "r-";
        if (folder == "depth") return "d-";
        if (folder == "mask") return "m-";
        return "";
    };
    auto is_image = [](const std::string& file, const std::string& prefix) {
        return file.size() > prefix.size() + 4 && file.rfind(prefix, 0) == 0 &&
               file.compare(file.size() - 4, 4, ".png") == 0;
    };
    std::vector<fs::path> foreign;
    for (const auto& entry : fs::directory_iterator(out_dir)) {
        const std::string file = entry.path().filename().string();
        if (entry.is_symlink()) {  // a render writes none
            foreign.push_back(entry.path());
            continue;
        }
        if (!entry.is_directory()) {
            if (!ours_or_temporary(file, {kStampFile, "categories.json"}))
                foreign.push_back(entry.path());
            continue;
        }
        if (!sequences.count(file)) {
            foreign.push_back(entry.path());
            continue;
        }
        const std::set<std::string> own_files{"frames.json", "init.txt", file + ".txt", "poses.txt",
                                              "visibility.txt"};
        for (const auto& inner : fs::directory_iterator(entry.path())) {
            const std::string name = inner.path().filename().string();
            const std::string prefix = image_prefix(name);
            if (inner.is_symlink()) {
                foreign.push_back(inner.path());
            } else if (!inner.is_directory()) {
                if (!ours_or_temporary(name, own_files)) foreign.push_back(inner.path());
            } else if (prefix.empty()) {
                foreign.push_back(inner.path());
            } else {
                for (const auto& image : fs::directory_iterator(inner.path()))
                    if (image.is_symlink() || image.is_directory() ||
                        !is_image(image.path().filename().string(), prefix))
                        foreign.push_back(image.path());
            }
        }
    }
    std::sort(foreign.begin(), foreign.end());
    return foreign;
}

// Throws Error naming what re-rendering out_dir would delete that a render did not write.
void RefuseForeignEntries(const fs::path& out_dir) {
    if (!fs::is_directory(out_dir)) return;
    const std::vector<fs::path> foreign = ForeignEntries(out_dir);
    if (foreign.empty()) return;
    constexpr size_t kNamed = 5;
    std::string names;
    for (size_t i = 0; i < foreign.size() && i < kNamed; ++i)
        names += (i ? ", " : "") + foreign[i].lexically_relative(out_dir).string() +
                 (fs::is_directory(foreign[i]) ? "/" : "");
    if (foreign.size() > kNamed)
        names += " and " + std::to_string(foreign.size() - kNamed) + " more";
    throw harness::Error(out_dir.string() + ": holds files that rgbdbench synth did not write (" +
                         names +
                         "); rendering the suite again would delete them: move them out, "
                         "or render into another folder");
}

}  // namespace

bool EnsureSynthesizedSuite(const fs::path& out_dir, const std::string& suite,
                            const SynthParams& params, std::ostream& log, bool force) {
    if (!force && IsSuiteCurrent(out_dir, suite, params)) return false;
    const fs::path parent = out_dir.has_parent_path() ? out_dir.parent_path() : fs::path(".");
    std::error_code ignored;
    fs::create_directories(parent, ignored);
    const RenderLock lock(parent / ("." + out_dir.filename().string() + ".lock"), log);
    // Another process may have rendered it while this one waited for the lock.
    if (!force && IsSuiteCurrent(out_dir, suite, params)) return false;
    if (fs::exists(out_dir) && !fs::is_empty(out_dir) && !fs::exists(out_dir / kStampFile))
        throw harness::Error(out_dir.string() +
                             ": exists and was not rendered by rgbdbench synth "
                             "(no " +
                             std::string(kStampFile) + "); refusing to replace it");
    RefuseForeignEntries(out_dir);
    if (lock.Held()) RemoveStalePartials(parent, out_dir.filename().string(), log);
    const fs::path partial =
        parent / (PartialPrefix(out_dir.filename().string()) + std::to_string(getpid()));
    log << "synth: rendering suite '" << suite << "' (seed " << params.seed << ") into "
        << out_dir.string() << "\n";
    fs::remove_all(partial);
    try {
        const double seconds = SynthesizeSuite(suite, partial, params, log);
        // Checked again: the render took a while, and the folder is in the user's hands.
        RefuseForeignEntries(out_dir);
        fs::remove_all(out_dir);
        fs::rename(partial, out_dir);
        log << "synth: rendered in " << std::fixed << std::setprecision(1) << seconds << " s\n";
    } catch (...) {
        std::error_code ec;
        fs::remove_all(partial, ec);
        throw;
    }
    return true;
}

}  // namespace rgbdbench::synth
