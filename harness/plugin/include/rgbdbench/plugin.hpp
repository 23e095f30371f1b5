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
//     RGBDBENCH_TRACKER_TYPE_WITH_SCHEMA("yours", "What it does", defaults, schema, YourTracker)
//   RGBDBENCH_PLUGIN_END()
//
// Exceptions thrown by the constructor, Init or Update never cross the C boundary: they are
// caught here and become a status code plus the message returned by last_error() (create:
// rgbdbench::BadParameters gives RGBDBENCH_BAD_PARAMETERS, anything else RGBDBENCH_ERROR).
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

// The opaque instance: a tracker plus its last error and the diagnostics it reported last (the
// arrays the result points into).
struct RgbdbenchInstance {
    std::unique_ptr<rgbdbench::Tracker> tracker;
    std::string last_error;
    std::vector<std::string> diagnostic_names;
    std::vector<const char*> diagnostic_name_pointers;
    std::vector<double> diagnostic_values;
};

namespace rgbdbench {
namespace detail {

inline void CopyError(const std::string& message, char* error, size_t capacity) {
    if (error == nullptr || capacity == 0) return;
    const size_t n = message.size() < capacity - 1 ? message.size() : capacity - 1;
    std::memcpy(error, message.data(), n);
    error[n] = '\0';
}

inline RgbdbenchStatus Create(const TypeEntry* entries, int count, const char* type,
                              const char* parameters, RgbdbenchInstance** instance, char* error,
                              size_t capacity) {
    if (instance == nullptr) return RGBDBENCH_ERROR;
    *instance = nullptr;
    try {
        const std::string wanted = type ? type : "";
        for (int i = 0; i < count; ++i) {
            if (wanted == entries[i].type.name) {
                std::unique_ptr<RgbdbenchInstance> made(new RgbdbenchInstance());
                made->tracker = entries[i].factory(parameters ? parameters : "{}");
                *instance = made.release();
                return RGBDBENCH_OK;
            }
        }
        std::string offered;
        for (int i = 0; i < count; ++i)
            offered += std::string(i ? ", " : "") + entries[i].type.name;
        CopyError("unknown tracker type '" + wanted + "'; this plugin offers: " + offered, error,
                  capacity);
    } catch (const BadParameters& e) {
        CopyError(e.what(), error, capacity);
        return RGBDBENCH_BAD_PARAMETERS;
    } catch (const std::exception& e) {
        CopyError(e.what(), error, capacity);
    } catch (...) {
        CopyError("unknown exception while creating the tracker", error, capacity);
    }
    return RGBDBENCH_ERROR;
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
        const size_t n = r.diagnostics.size();
        instance->diagnostic_names.resize(n);
        instance->diagnostic_name_pointers.resize(n);
        instance->diagnostic_values.resize(n);
        for (size_t i = 0; i < n; ++i) {
            instance->diagnostic_names[i] = std::move(r.diagnostics[i].first);
            instance->diagnostic_name_pointers[i] = instance->diagnostic_names[i].c_str();
            instance->diagnostic_values[i] = r.diagnostics[i].second;
        }
        result->present = r.present ? 1 : 0;
        result->box = r.box;
        result->confidence = r.confidence;
        result->diagnostic_count = static_cast<int32_t>(n);
        result->diagnostic_names = n ? instance->diagnostic_name_pointers.data() : nullptr;
        result->diagnostic_values = n ? instance->diagnostic_values.data() : nullptr;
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
#define RGBDBENCH_PLUGIN_BEGIN(plugin_name, plugin_version)     \
    namespace {                                                 \
    const char* const kRgbdbenchPluginName = plugin_name;       \
    const char* const kRgbdbenchPluginVersion = plugin_version; \
    const ::rgbdbench::detail::TypeEntry kRgbdbenchTypeEntries[] = {
// One tracker type: name, one-line description, default parameters (JSON), the class.
#define RGBDBENCH_TRACKER_TYPE(name, description, default_json, TrackerClass) \
    {{name, description, default_json, nullptr}, &::rgbdbench::detail::Make<TrackerClass>},

// The same with a parameter schema (a JSON array, see RgbdbenchTrackerType in plugin_abi.h).
#define RGBDBENCH_TRACKER_TYPE_WITH_SCHEMA(name, description, default_json, schema_json, \
                                           TrackerClass)                                 \
    {{name, description, default_json, schema_json}, &::rgbdbench::detail::Make<TrackerClass>},

// Closes the list and defines the exported entry function.
#define RGBDBENCH_PLUGIN_END()                                                                     \
    }                                                                                              \
    ;                                                                                              \
    constexpr int kRgbdbenchTypeCount =                                                            \
        static_cast<int>(sizeof(kRgbdbenchTypeEntries) / sizeof(kRgbdbenchTypeEntries[0]));        \
    struct RgbdbenchTypeTable {                                                                    \
        RgbdbenchTrackerType types[kRgbdbenchTypeCount];                                           \
        RgbdbenchTypeTable() {                                                                     \
            for (int i = 0; i < kRgbdbenchTypeCount; ++i)                                          \
                types[i] = kRgbdbenchTypeEntries[i].type;                                          \
        }                                                                                          \
    };                                                                                             \
    RgbdbenchStatus RgbdbenchCreate(const char* t, const char* p, RgbdbenchInstance** i, char* e,  \
                                    size_t c) {                                                    \
        return ::rgbdbench::detail::Create(kRgbdbenchTypeEntries, kRgbdbenchTypeCount, t, p, i, e, \
                                           c);                                                     \
    }                                                                                              \
    }                                                                                              \
    extern "C" RGBDBENCH_EXPORT const RgbdbenchPlugin* rgbdbench_plugin_entry(void) {              \
        static const RgbdbenchTypeTable table;                                                     \
        static const RgbdbenchPlugin plugin = {RGBDBENCH_ABI_VERSION,                              \
                                               sizeof(RgbdbenchPlugin),                            \
                                               kRgbdbenchPluginName,                               \
                                               kRgbdbenchPluginVersion,                            \
                                               kRgbdbenchTypeCount,                                \
                                               sizeof(RgbdbenchTrackerType),                       \
                                               table.types,                                        \
                                               &RgbdbenchCreate,                                   \
                                               &::rgbdbench::detail::Init,                         \
                                               &::rgbdbench::detail::Update,                       \
                                               &::rgbdbench::detail::Destroy,                      \
                                               &::rgbdbench::detail::LastError};                   \
        return &plugin;                                                                            \
    }

#endif  // RGBDBENCH_PLUGIN_HPP
