// The "trax" plugin: one tracker type, "trax", that runs an external tracker program over the
// VOT toolkit's TraX protocol (a Python tracker, a MATLAB wrapper, a tracker in any language).
#include <rgbdbench/plugin.hpp>

#include "TraxParameters.h"
#include "TraxTracker.h"

RGBDBENCH_PLUGIN_BEGIN("trax", "1.0.0")
RGBDBENCH_TRACKER_TYPE_WITH_SCHEMA("trax",
                                   "an external tracker program speaking TraX (protocol 1-4) on "
                                   "its standard input and output",
                                   rgbdbench::trax::TraxDefaultParametersJson(),
                                   rgbdbench::trax::TraxParameterSchemaJson(),
                                   rgbdbench::trax::TraxTracker)
RGBDBENCH_PLUGIN_END()
