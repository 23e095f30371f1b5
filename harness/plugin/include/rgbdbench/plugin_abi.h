/*
 * rgbdbench tracker plugin ABI.
 *
 * This is the only header a plugin has to implement against. It is plain C so that a plugin can
 * be written in any language and built with any compiler: no C++ types, no exceptions and no
 * allocations cross the boundary. A C++ author should use <rgbdbench/plugin.hpp>, which turns an
 * ordinary class into this table.
 *
 * A plugin is a shared library exporting one function, RGBDBENCH_PLUGIN_ENTRY_NAME, that returns
 * a pointer to a static RgbdbenchPlugin table. The harness checks abi_version before it reads any
 * other field and refuses a plugin built against another version, naming both versions.
 *
 * Lifetime and threading:
 *  - The table and every string it points to stay valid while the library is loaded.
 *  - The harness may create several instances at once and drive them from different threads;
 *    one instance is only ever used by one thread at a time.
 *  - Strings returned by an instance (last_error) stay valid until the next call on it.
 *  - Frame memory is owned by the harness and valid only during the call.
 *
 * Increment RGBDBENCH_ABI_VERSION on any change to a struct layout or a function signature.
 */
#ifndef RGBDBENCH_PLUGIN_ABI_H
#define RGBDBENCH_PLUGIN_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RGBDBENCH_ABI_VERSION 1u
#define RGBDBENCH_PLUGIN_ENTRY_NAME "rgbdbench_plugin_entry"

#if defined(_WIN32)
#define RGBDBENCH_EXPORT __declspec(dllexport)
#else
#define RGBDBENCH_EXPORT __attribute__((visibility("default")))
#endif

/* Status codes of every call that can fail. On failure last_error() says why. */
typedef enum RgbdbenchStatus {
    RGBDBENCH_OK = 0,
    RGBDBENCH_ERROR = 1,           /* any failure inside the tracker */
    RGBDBENCH_BAD_PARAMETERS = 2   /* the parameter JSON was rejected (unknown key, bad type...) */
} RgbdbenchStatus;

/* Pinhole intrinsics in pixels (fx, fy focal lengths; cx, cy principal point). */
typedef struct RgbdbenchIntrinsics {
    double fx, fy, cx, cy;
} RgbdbenchIntrinsics;

/*
 * One RGB-D frame. rgb is 8-bit interleaved R,G,B (in that order); depth is 16-bit millimetres,
 * 0 = missing. Strides are in bytes. depth may be NULL for colour-only data; then
 * depth_stride_bytes is 0. Both images have the same width and height.
 */
typedef struct RgbdbenchFrame {
    int32_t width;
    int32_t height;
    const uint8_t* rgb;
    int64_t rgb_stride_bytes;
    const uint16_t* depth;
    int64_t depth_stride_bytes;
    RgbdbenchIntrinsics intrinsics;
    int32_t frame_index; /* 0-based position in the sequence */
} RgbdbenchFrame;

/* Axis-aligned box in continuous pixel coordinates: top-left (x, y), size (w, h). */
typedef struct RgbdbenchBox {
    double x, y, w, h;
} RgbdbenchBox;

#define RGBDBENCH_MAX_DIAGNOSTICS 16

/*
 * What a tracker returns per frame. present = 0 means the tracker reports the target absent
 * (then box is ignored). confidence is any real number, larger = more certain; trackers without
 * a notion of confidence return 1 when present and 0 when absent.
 * Diagnostics are optional named numbers (e.g. "peak_response"); names must stay valid until the
 * next call on the instance and be the same set in every frame.
 */
typedef struct RgbdbenchResult {
    int32_t present;
    RgbdbenchBox box;
    double confidence;
    int32_t diagnostic_count;
    const char* diagnostic_names[RGBDBENCH_MAX_DIAGNOSTICS];
    double diagnostic_values[RGBDBENCH_MAX_DIAGNOSTICS];
} RgbdbenchResult;

/* A tracker type offered by the plugin, with its default parameters as a JSON object. */
typedef struct RgbdbenchTrackerType {
    const char* name;               /* e.g. "csrt" */
    const char* description;        /* one line */
    const char* default_parameters; /* JSON object text, e.g. "{\"padding\": 3.0}" */
} RgbdbenchTrackerType;

typedef struct RgbdbenchInstance RgbdbenchInstance; /* opaque */

typedef struct RgbdbenchPlugin {
    uint32_t abi_version; /* must equal RGBDBENCH_ABI_VERSION; checked first */
    const char* plugin_name;
    const char* plugin_version;
    int32_t tracker_type_count;
    const RgbdbenchTrackerType* tracker_types;

    /*
     * Creates an instance of tracker_type with parameters (a JSON object that may omit keys; the
     * defaults apply). On failure returns NULL and writes a NUL-terminated message of at most
     * error_capacity bytes into error.
     */
    RgbdbenchInstance* (*create)(const char* tracker_type, const char* parameters_json,
                                 char* error, size_t error_capacity);
    /* Starts tracking the object in box on the first frame. */
    RgbdbenchStatus (*init)(RgbdbenchInstance* instance, const RgbdbenchFrame* frame,
                            RgbdbenchBox box);
    /* Tracks into the next frame and fills result. */
    RgbdbenchStatus (*update)(RgbdbenchInstance* instance, const RgbdbenchFrame* frame,
                              RgbdbenchResult* result);
    /* Frees the instance; NULL is allowed. */
    void (*destroy)(RgbdbenchInstance* instance);
    /* The message of the last failed call on this instance ("" if none). */
    const char* (*last_error)(const RgbdbenchInstance* instance);
} RgbdbenchPlugin;

/* The one symbol a plugin exports. */
typedef const RgbdbenchPlugin* (*RgbdbenchPluginEntry)(void);

#ifdef __cplusplus
}
#endif

#endif /* RGBDBENCH_PLUGIN_ABI_H */
