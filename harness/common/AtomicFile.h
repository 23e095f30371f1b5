// Writing a file so that a reader never sees half of it: write a temporary file in the same
// folder, flush it to disk, then rename it over the target (atomic on POSIX file systems, also
// when several processes or nodes write into one shared folder).
#pragma once

#include <filesystem>
#include <string_view>

namespace rgbdbench::harness {

// Creates parent folders as needed. Throws Error naming the path on failure; the target is then
// unchanged.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace rgbdbench::harness
