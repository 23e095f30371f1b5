#include "harness/trax/Base64.h"

#include <array>
#include <cstdint>

namespace rgbdbench::trax {

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

constexpr std::array<int8_t, 256> DecodeTable() {
    std::array<int8_t, 256> table{};
    for (auto& v : table) v = -1;
    for (int i = 0; i < 64; ++i)
        table[static_cast<unsigned char>(kAlphabet[i])] = static_cast<int8_t>(i);
    return table;
}

constexpr std::array<int8_t, 256> kDecode = DecodeTable();

}  // namespace

std::string Base64Encode(std::string_view bytes) {
    std::string out((bytes.size() + 2) / 3 * 4, '=');
    const auto* in = reinterpret_cast<const uint8_t*>(bytes.data());
    char* o = out.data();
    size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3, o += 4) {
        const uint32_t v = (in[i] << 16) | (in[i + 1] << 8) | in[i + 2];
        o[0] = kAlphabet[(v >> 18) & 63];
        o[1] = kAlphabet[(v >> 12) & 63];
        o[2] = kAlphabet[(v >> 6) & 63];
        o[3] = kAlphabet[v & 63];
    }
    const size_t left = bytes.size() - i;
    if (left > 0) {
        uint32_t v = in[i] << 16;
        if (left == 2) v |= in[i + 1] << 8;
        o[0] = kAlphabet[(v >> 18) & 63];
        o[1] = kAlphabet[(v >> 12) & 63];
        if (left == 2) o[2] = kAlphabet[(v >> 6) & 63];  // else stays '=', as o[3] does
    }
    return out;
}

std::optional<std::string> Base64Decode(std::string_view text) {
    if (text.size() % 4 != 0) return std::nullopt;
    size_t padding = 0;
    if (!text.empty() && text.back() == '=') ++padding;
    if (text.size() >= 2 && text[text.size() - 2] == '=') ++padding;
    std::string out(text.size() / 4 * 3 - padding, '\0');
    char* o = out.data();
    for (size_t i = 0; i < text.size(); i += 4) {
        const bool last = i + 4 == text.size();
        const size_t data = last ? 4 - padding : 4;  // characters of this group that carry bits
        uint32_t v = 0;
        for (size_t k = 0; k < 4; ++k) {
            const int8_t d = k < data ? kDecode[static_cast<unsigned char>(text[i + k])] : 0;
            if (d < 0) return std::nullopt;  // outside the alphabet, or '=' before the end
            v = (v << 6) | static_cast<uint32_t>(d);
        }
        *o++ = static_cast<char>((v >> 16) & 255);
        if (data > 2) *o++ = static_cast<char>((v >> 8) & 255);
        if (data > 3) *o++ = static_cast<char>(v & 255);
    }
    return out;
}

}  // namespace rgbdbench::trax
