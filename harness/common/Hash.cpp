#include "harness/common/Hash.h"

#include <cstdio>
#include <fstream>
#include <vector>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

Hasher& Hasher::Add(std::string_view bytes) {
    for (unsigned char c : bytes) {
        state_ ^= c;
        state_ *= 1099511628211ull;
    }
    return *this;
}

Hasher& Hasher::Add(std::uint64_t value) {
    char bytes[8];
    for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((value >> (8 * i)) & 0xff);
    return Add(std::string_view(bytes, 8));
}

std::string Hasher::Hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(state_));
    return text;
}

std::string HashFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string() + ": cannot open for hashing");
    Hasher hasher;
    std::vector<char> buffer(1 << 16);
    while (in) {
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        hasher.Add(std::string_view(buffer.data(), static_cast<size_t>(in.gcount())));
    }
    return hasher.Hex();
}

}  // namespace rgbdbench::harness
