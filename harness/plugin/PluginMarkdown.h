// `rgbdbench plugins --markdown`: the parameter tables of docs/ (e.g. docs/otr.md), rendered
// from what the plugins declare (their defaults and published parameter schemas), so the
// documentation is generated from the code and a test can tell when it is out of date.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "harness/plugin/Plugin.h"

namespace rgbdbench::harness {

// One tracker type: a heading "plugin/type", its description and a table of its parameters.
// With a schema (type.has_schema): the schema's order, and for each parameter its default, its
// type and range (DescribeRange) and its description. Without: the defaults in key order, each
// with its JSON type.
std::string TrackerTypeMarkdown(const std::string& plugin, const TrackerTypeInfo& type);

// Every tracker type of the plugin named `plugin` (of every plugin when empty), one after the
// other. Throws Error listing the plugins found when `plugin` names none of them.
std::string PluginsMarkdown(const std::vector<std::shared_ptr<const Plugin>>& plugins,
                            const std::string& plugin);

}  // namespace rgbdbench::harness
