// Base64 (RFC 4648, standard alphabet, '=' padding), as TraX memory and buffer images use it.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace rgbdbench::trax {

std::string Base64Encode(std::string_view bytes);

// nullopt for text that is not padded base64 of the standard alphabet (a length that is not a
// multiple of 4, a character outside the alphabet, padding anywhere but at the end).
std::optional<std::string> Base64Decode(std::string_view text);

}  // namespace rgbdbench::trax
