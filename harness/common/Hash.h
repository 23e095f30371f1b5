// Content hashes that key cached results (FNV-1a, 64 bit, printed as 16 hex digits). Not
// cryptographic: they detect changed inputs, they do not defend against adversaries.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace rgbdbench::harness {

class Hasher {
public:
    Hasher& Add(std::string_view bytes);
    Hasher& Add(std::uint64_t value);
    std::uint64_t Value() const { return state_; }
    std::string Hex() const;

private:
    std::uint64_t state_ = 14695981039346656037ull;
};

// Hash of a file's bytes; throws Error naming the file if it cannot be read.
std::string HashFile(const std::filesystem::path& path);

}  // namespace rgbdbench::harness
