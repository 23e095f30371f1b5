// Header-only C++ helper for writing an rgbdbench tracker plugin as an ordinary class.
//
//   class MyTracker : public rgbdbench::Tracker {
//    public:
//     explicit MyTracker(const std::string& parameters_json);   // throw BadParameters on bad JSON
//     void Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) override;
//     rgbdbench::TrackResult Update(const RgbdbenchFrame& frame) override;
//   };
//   RGBDBENCH_PLUGIN_BEGIN("my_plugin", "1.0")
//     RGBDBENCH_TRACKER_TYPE("mine", "What it does", "{\"radius_px\": 10}", MyTracker)
//   RGBDBENCH_PLUGIN_END()
//
// Exceptions thrown by the constructor, Init or Update never cross the C boundary: they are
// caught here and become a status code plus the message returned by last_error().
// Only the C ABI (plugin_abi.h) is seen by the harness, so this helper may change freely.
#ifndef RGBDBENCH_PLUGIN_HPP
#define RGBDBENCH_PLUGIN_HPP

#include <rgbdbench/plugin_abi.h>

#include <cstring>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rgbdbench {

// Thrown by a tracker's constructor when its parameter JSON is unacceptable.
class BadParameters : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// What Tracker::Update returns. Absent() and At() build the two usual cases.
struct TrackResult {
    bool present = false;
    RgbdbenchBox box{0, 0, 0, 0};
    double confidence = 0.0;
    std::vector<std::pair<std::string, double>> diagnostics;

    static TrackResult Absent(double confidence = 0.0) {
        TrackResult r;
        r.confidence = confidence;
        return r;
    }
    static TrackResult At(const RgbdbenchBox& box, double confidence = 1.0) {
        TrackResult r;
        r.present = true;
        r.box = box;
        r.confidence = confidence;
        return r;
    }
};

class Tracker {
public:
    virtual ~Tracker() = default;
    virtual void Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) = 0;
    virtual TrackResult Update(const RgbdbenchFrame& frame) = 0;
};

// Pixel accessors for a frame (no copies).
inline const uint8_t* RgbRow(const RgbdbenchFrame& f, int y) {
    return f.rgb + static_cast<int64_t>(y) * f.rgb_stride_bytes;
}
inline const uint16_t* DepthRow(const RgbdbenchFrame& f, int y) {
    return reinterpret_cast<const uint16_t*>(reinterpret_cast<const uint8_t*>(f.depth) +
                                             static_cast<int64_t>(y) * f.depth_stride_bytes);
}

namespace detail {

using Factory = std::unique_ptr<Tracker> (*)(const std::string&);

struct TypeEntry {
    RgbdbenchTrackerType type;
    Factory factory;
};

template <class T>
std::unique_ptr<Tracker> Make(const std::string& parameters) {
    return std::unique_ptr<Tracker>(new T(parameters));
}

}  // namespace detail
}  // namespace rgbdbench

// The opaque instance: a tracker plus its last error and the diagnostic names it reported.
struct RgbdbenchInstance {
    std::unique_ptr<rgbdbench::Tracker> tracker;
    std::string last_error;
    std::vector<std::string> diagnostic_names;
};

namespace rgbdbench {
namespace detail {

inline void CopyError(const std::string& message, char* error, size_t capacity) {
    if (error == nullptr || capacity == 0) return;
    const size_t n = message.size() < capacity - 1 ? message.size() : capacity - 1;
    std::memcpy(error, message.data(), n);
    error[n] = '\0';
}

inline RgbdbenchInstance* Create(const TypeEntry* entries, int count, const char* type,
                                 const char* parameters, char* error, size_t capacity) {
    try {
        const std::string wanted = type ? type : "";
        for (int i = 0; i < count; ++i) {
            if (wanted == entries[i].type.name) {
                std::unique_ptr<RgbdbenchInstance> instance(new RgbdbenchInstance());
                instance->tracker = entries[i].factory(parameters ? parameters : "{}");
                return instance.release();
            }
        }
        std::string offered;
        for (int i = 0; i < count; ++i) offered += std::string(i ? ", " : "") + entries[i].type.name;
        CopyError("unknown tracker type '" + wanted + "'; this plugin offers: " + offered, error,
                  capacity);
    } catch (const std::exception& e) {
        CopyError(e.what(), error, capacity);
    } catch (...) {
        CopyError("unknown exception while creating the tracker", error, capacity);
    }
    return nullptr;
}

inline RgbdbenchStatus Init(RgbdbenchInstance* instance, const RgbdbenchFrame* frame,
                            RgbdbenchBox box) {
    if (instance == nullptr || frame == nullptr) return RGBDBENCH_ERROR;
    try {
        instance->last_error.clear();
        instance->tracker->Init(*frame, box);
        return RGBDBENCH_OK;
    } catch (const std::exception& e) {
        instance->last_error = e.what();
    } catch (...) {
        instance->last_error = "unknown exception in init";
    }
    return RGBDBENCH_ERROR;
}

inline RgbdbenchStatus Update(RgbdbenchInstance* instance, const RgbdbenchFrame* frame,
                              RgbdbenchResult* result) {
    if (instance == nullptr || frame == nullptr || result == nullptr) return RGBDBENCH_ERROR;
    try {
        instance->last_error.clear();
        TrackResult r = instance->tracker->Update(*frame);
        if (r.diagnostics.size() > RGBDBENCH_MAX_DIAGNOSTICS)
            throw std::runtime_error("more than RGBDBENCH_MAX_DIAGNOSTICS diagnostics");
        result->present = r.present ? 1 : 0;
        result->box = r.box;
        result->confidence = r.confidence;
        result->diagnostic_count = static_cast<int32_t>(r.diagnostics.size());
        instance->diagnostic_names.resize(r.diagnostics.size());
        for (size_t i = 0; i < r.diagnostics.size(); ++i) {
            instance->diagnostic_names[i] = std::move(r.diagnostics[i].first);
            result->diagnostic_names[i] = instance->diagnostic_names[i].c_str();
            result->diagnostic_values[i] = r.diagnostics[i].second;
        }
        return RGBDBENCH_OK;
    } catch (const std::exception& e) {
        instance->last_error = e.what();
    } catch (...) {
        instance->last_error = "unknown exception in update";
    }
    return RGBDBENCH_ERROR;
}

inline void Destroy(RgbdbenchInstance* instance) { delete instance; }

inline const char* LastError(const RgbdbenchInstance* instance) {
    return instance ? instance->last_error.c_str() : "no instance";
}

}  // namespace detail
}  // namespace rgbdbench

// Opens the plugin's type list. Use once per plugin, in one source file.
#define RGBDBENCH_PLUGIN_BEGIN(plugin_name, plugin_version)                 \
    namespace {                                                             \
    const char* const kRgbdbenchPluginName = plugin_name;                  \
    const char* const kRgbdbenchPluginVersion = plugin_version;            \
    const ::rgbdbench::detail::TypeEntry kRgbdbenchTypeEntries[] = {

// One tracker type: name, one-line description, default parameters (JSON), the class.
#define RGBDBENCH_TRACKER_TYPE(name, description, default_json, TrackerClass) \
    {{name, description, default_json}, &::rgbdbench::detail::Make<TrackerClass>},

// Closes the list and defines the exported entry function.
#define RGBDBENCH_PLUGIN_END()                                                                 \
    }                                                                                          \
    ;                                                                                          \
    constexpr int kRgbdbenchTypeCount =                                                        \
        static_cast<int>(sizeof(kRgbdbenchTypeEntries) / sizeof(kRgbdbenchTypeEntries[0]));    \
    struct RgbdbenchTypeTable {                                                                \
        RgbdbenchTrackerType types[kRgbdbenchTypeCount];                                       \
        RgbdbenchTypeTable() {                                                                 \
            for (int i = 0; i < kRgbdbenchTypeCount; ++i) types[i] = kRgbdbenchTypeEntries[i].type; \
        }                                                                                      \
    };                                                                                         \
    RgbdbenchInstance* RgbdbenchCreate(const char* t, const char* p, char* e, size_t c) {      \
        return ::rgbdbench::detail::Create(kRgbdbenchTypeEntries, kRgbdbenchTypeCount, t, p, e, c); \
    }                                                                                          \
    }                                                                                          \
    extern "C" RGBDBENCH_EXPORT const RgbdbenchPlugin* rgbdbench_plugin_entry(void) {          \
        static const RgbdbenchTypeTable table;                                                 \
        static const RgbdbenchPlugin plugin = {RGBDBENCH_ABI_VERSION,                          \
                                               kRgbdbenchPluginName,                           \
                                               kRgbdbenchPluginVersion,                        \
                                               kRgbdbenchTypeCount,                            \
                                               table.types,                                    \
                                               &RgbdbenchCreate,                               \
                                               &::rgbdbench::detail::Init,                     \
                                               &::rgbdbench::detail::Update,                   \
                                               &::rgbdbench::detail::Destroy,                  \
                                               &::rgbdbench::detail::LastError};               \
        return &plugin;                                                                        \
    }

#endif  // RGBDBENCH_PLUGIN_HPP
