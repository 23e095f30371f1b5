// Escaping text for XML and HTML (SVG plots, the HTML page and tables).
#pragma once

#include <string>

namespace rgbdbench::harness {

// & < > " ' become entities; valid in XML, SVG and HTML alike.
std::string EscapeMarkup(const std::string& text);

}  // namespace rgbdbench::harness
