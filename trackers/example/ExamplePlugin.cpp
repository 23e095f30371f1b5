// The plugin table: the one exported symbol (rgbdbench_plugin_entry) and the tracker types this
// library offers. Rename "example" and "template_matcher" for your own plugin; a library may list
// several types (see trackers/opencv/OpenCvPlugin.cpp). Compile this in exactly one source file.
#include <rgbdbench/plugin.hpp>

#include "TemplateMatcher.h"

//                     plugin name  plugin version
RGBDBENCH_PLUGIN_BEGIN("example", "1.0.0")
//                                 type name           one-line description
RGBDBENCH_TRACKER_TYPE_WITH_SCHEMA("template_matcher",
                                   "NCC template matching in a search window (example)",
                                   // default parameters (JSON), parameter schema (JSON), the class
                                   example::TemplateMatcherDefaultParametersJson(),
                                   example::TemplateMatcherParameterSchemaJson(),
                                   example::TemplateMatcher)
RGBDBENCH_PLUGIN_END()
