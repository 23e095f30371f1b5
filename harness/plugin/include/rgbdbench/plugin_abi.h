/*
 * rgbdbench tracker plugin ABI, version 2.
 *
 * This is the only header a plugin has to implement against. It is plain C so that a plugin can
 * be written in any language and built with any compiler: no C++ types, no exceptions and no
 * allocations cross the boundary. A C++ author should use <rgbdbench/plugin.hpp>, which turns an
 * ordinary class into this table.
 *
 * A plugin is a shared library exporting one function, RGBDBENCH_PLUGIN_ENTRY_NAME, that returns
 * a pointer to a static RgbdbenchPlugin table. The harness checks abi_version before it reads any
 * other field and refuses a plugin built against another version (version 1 included), naming
 * both versions.
 *
 * Growing without breaking: every struct that crosses the boundary starts with (or, for the
 * table, carries) a struct_size field, the sizeof of that struct in the header its writer was
 * built with. Within ABI version 2, fields are only ever appended; a reader uses a field only
 * when struct_size covers it (RGBDBENCH_HAS_FIELD), and a writer zero-fills what it does not
 * know, so zero always means "not given". Everything declared below, the version-2 base
 * layout, is always present; a struct_size of 0 (a caller that zero-initialised the struct and
 * never set it) means exactly that base layout. RGBDBENCH_ABI_VERSION changes only when a
 * field is removed, moved or changes meaning, or a function signature changes.
 *
 * Lifetime and threading:
 *  - The table and every string it points to stay valid while the library is loaded.
 *  - The harness may create several instances at once and drive them from different threads;
 *    one instance is only ever used by one thread at a time.
 *  - Memory an instance returns (last_error, the diagnostic arrays and names) stays valid until
 *    the next call on that instance.
 *  - Frame memory (pixels and path strings) is owned by the harness and valid only during the
 *    call.
 */
#ifndef RGBDBENCH_PLUGIN_ABI_H
#define RGBDBENCH_PLUGIN_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RGBDBENCH_ABI_VERSION 2u
#define RGBDBENCH_PLUGIN_ENTRY_NAME "rgbdbench_plugin_entry"

#if defined(_WIN32)
#define RGBDBENCH_EXPORT __declspec(dllexport)
#else
#define RGBDBENCH_EXPORT __attribute__((visibility("default")))
#endif

/*
 * Whether the struct *p (with a struct_size member) holds member: its writer's struct_size
 * covers it. Fields of the version-2 base layout are always there; use this for later ones.
 */
#define RGBDBENCH_HAS_FIELD(p, type, member) \
    ((p)->struct_size >= offsetof(type, member) + sizeof(((type*)0)->member))

/* Status codes of every call that can fail. On failure last_error() (create: error) says why. */
typedef enum RgbdbenchStatus {
    RGBDBENCH_OK = 0,
    RGBDBENCH_ERROR = 1,         /* any failure inside the tracker */
    RGBDBENCH_BAD_PARAMETERS = 2 /* the parameter JSON was rejected (unknown key, bad type...) */
} RgbdbenchStatus;

/* Pinhole intrinsics in pixels (fx, fy focal lengths; cx, cy principal point). */
typedef struct RgbdbenchIntrinsics {
    double fx, fy, cx, cy;
} RgbdbenchIntrinsics;

/* How the depth file named by RgbdbenchFrame.depth_path stores depth. */
typedef enum RgbdbenchDepthFile {
    RGBDBENCH_DEPTH_FILE_MILLIMETRES = 0,    /* 16-bit PNG of millimetres, 0 = missing */
    RGBDBENCH_DEPTH_FILE_PTB_BIT_ROTATED = 1 /* raw PTB: mm = (v >> 3) | ((v & 7) << 13) */
} RgbdbenchDepthFile;

/*
 * One RGB-D frame. rgb is 8-bit interleaved R,G,B (in that order); depth is 16-bit millimetres,
 * 0 = missing, already decoded whatever its file holds. Strides are in bytes. depth may be NULL
 * for colour-only data; then depth_stride_bytes is 0. Both images have the same width and
 * height.
 *
 * rgb_path and depth_path name the files the two images were decoded from (absolute, or
 * relative to the process's working directory), so that a plugin handing frames on to another
 * program can pass the files instead of the pixels; either may be NULL (not decoded from a
 * file, or not known). depth_file_encoding says what depth_path holds: only for
 * RGBDBENCH_DEPTH_FILE_MILLIMETRES is the file's content what depth holds.
 */
typedef struct RgbdbenchFrame {
    uint32_t struct_size; /* sizeof(RgbdbenchFrame) of the harness; 0 = the version-2 base */
    int32_t width;
    int32_t height;
    const uint8_t* rgb;
    int64_t rgb_stride_bytes;
    const uint16_t* depth;
    int64_t depth_stride_bytes;
    RgbdbenchIntrinsics intrinsics;
    int32_t frame_index;         /* 0-based position in the sequence */
    int32_t depth_file_encoding; /* an RgbdbenchDepthFile; meaningful when depth_path is set */
    const char* rgb_path;        /* 8-bit colour PNG or JPEG, or NULL */
    const char* depth_path;      /* 16-bit depth PNG, or NULL */
} RgbdbenchFrame;

/* Axis-aligned box in continuous pixel coordinates: top-left (x, y), size (w, h). */
typedef struct RgbdbenchBox {
    double x, y, w, h;
} RgbdbenchBox;

/*
 * What a tracker returns per frame; the harness zero-fills it and sets struct_size before the
 * call. present = 0 means the tracker reports the target absent (then box is ignored).
 * confidence is any real number, larger = more certain; trackers without a notion of
 * confidence return 1 when present and 0 when absent.
 * Diagnostics are optional named numbers (e.g. "peak_response"), any number of them: two arrays
 * of diagnostic_count entries owned by the instance (valid until its next call); report the
 * same names in every frame. diagnostic_count 0 needs no arrays.
 */
typedef struct RgbdbenchResult {
    uint32_t struct_size; /* sizeof(RgbdbenchResult) of the harness; 0 = the version-2 base */
    int32_t present;
    RgbdbenchBox box;
    double confidence;
    int32_t diagnostic_count;
    const char* const* diagnostic_names;
    const double* diagnostic_values;
} RgbdbenchResult;

/*
 * A tracker type offered by the plugin.
 *
 * default_parameters: a JSON object listing every parameter with its default.
 * parameter_schema: NULL, or a JSON array with one object per parameter of default_parameters
 * (the same keys), in the order a reader should see them:
 *   {"key": "search_radius_px", "type": "integer", "default": 20, "min": 1, "max": 500,
 *    "description": "how far the target may move between frames, px"}
 * "type" is "boolean", "integer", "number", "string", "array" or "object"; "default" equals
 * default_parameters' value; "description" is one line and names the unit. Optional: "min"
 * and "max" (numbers, inclusive) for integer and number parameters, "choices" (an array of the
 * allowed values) for any type. The harness checks the schema when it loads the plugin and
 * every configured value against it; `rgbdbench plugins --json` prints it.
 */
typedef struct RgbdbenchTrackerType {
    const char* name;               /* e.g. "csrt" */
    const char* description;        /* one line */
    const char* default_parameters; /* JSON object text, e.g. "{\"padding\": 3.0}" */
    const char* parameter_schema;   /* JSON array text, or NULL */
} RgbdbenchTrackerType;

typedef struct RgbdbenchInstance RgbdbenchInstance; /* opaque */

typedef struct RgbdbenchPlugin {
    uint32_t abi_version; /* must equal RGBDBENCH_ABI_VERSION; checked first */
    uint32_t struct_size; /* sizeof(RgbdbenchPlugin) of the plugin */
    const char* plugin_name;
    const char* plugin_version;
    int32_t tracker_type_count;
    uint32_t tracker_type_size; /* sizeof(RgbdbenchTrackerType) of the plugin: the array stride */
    const RgbdbenchTrackerType* tracker_types;

    /*
     * Creates an instance of tracker_type with parameters (a JSON object that may omit keys; the
     * defaults apply) into *instance. On failure leaves *instance NULL, returns
     * RGBDBENCH_BAD_PARAMETERS when the parameters are unacceptable (unknown key, wrong type,
     * out of range: the message names the key) or RGBDBENCH_ERROR for anything else (an unknown
     * tracker type, a resource that cannot be had), and writes a NUL-terminated message of at
     * most error_capacity bytes into error.
     */
    RgbdbenchStatus (*create)(const char* tracker_type, const char* parameters_json,
                              RgbdbenchInstance** instance, char* error, size_t error_capacity);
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
