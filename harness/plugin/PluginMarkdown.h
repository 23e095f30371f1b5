// `rgbdbench plugins --markdown`: the parameter tables of docs/ (e.g. docs/otr.md), rendered
// from the same JSON document `rgbdbench plugins --json` prints, so the documentation is
// generated from what the plugins declare and a test can tell when it is out of date.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace rgbdbench::harness {

// `plugins` is the "plugins" array of `plugins --json`. One section per tracker type of the
// plugin named `plugin` (every plugin when empty): a heading, the type's description and a
// table of its parameters. A type that publishes a parameter schema ("schema": an array of
// {"key", "type", "default", "min", "max", "choices", "description"}) gets the schema's order
// and columns; otherwise its defaults, in key order, with the JSON type of each default.
// Throws harness::Error when `plugin` names no plugin of the list.
std::string PluginsMarkdown(const nlohmann::json& plugins, const std::string& plugin);

}  // namespace rgbdbench::harness
