#include "harness/dataset/ImageHeader.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

namespace {

std::uint32_t BigEndian(const unsigned char* bytes, int count) {
    std::uint32_t value = 0;
    for (int i = 0; i < count; ++i) value = (value << 8) | bytes[i];
    return value;
}

// PNG: 8-byte signature, then the IHDR chunk (length, "IHDR", width, height).
std::optional<metrics::ImageSize> PngSize(std::ifstream& in) {
    std::array<unsigned char, 24> head{};
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(head.data()), head.size())) return std::nullopt;
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (!std::equal(head.begin(), head.begin() + 8, kSignature)) return std::nullopt;
    if (std::string(head.begin() + 12, head.begin() + 16) != "IHDR") return std::nullopt;
    return metrics::ImageSize{static_cast<int>(BigEndian(&head[16], 4)),
                              static_cast<int>(BigEndian(&head[20], 4))};
}

// JPEG: markers FF xx; every segment but SOI/EOI/RSTn/TEM carries a 2-byte length; the frame
// header (SOF0-SOF15 except DHT C4, JPG C8, DAC CC) holds precision, height, width.
std::optional<metrics::ImageSize> JpegSize(std::ifstream& in) {
    in.seekg(0);
    unsigned char soi[2];
    if (!in.read(reinterpret_cast<char*>(soi), 2) || soi[0] != 0xFF || soi[1] != 0xD8)
        return std::nullopt;
    while (in) {
        int byte = in.get();
        if (byte != 0xFF) return std::nullopt;
        while (byte == 0xFF) byte = in.get();  // fill bytes
        if (byte == EOF) return std::nullopt;
        const int marker = byte;
        if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;
        if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // no frame header before scan
        unsigned char length_bytes[2];
        if (!in.read(reinterpret_cast<char*>(length_bytes), 2)) return std::nullopt;
        const std::uint32_t length = BigEndian(length_bytes, 2);
        if (length < 2) return std::nullopt;
        const bool frame_header =
            marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (frame_header) {
            unsigned char sof[5];
            if (length < 7 || !in.read(reinterpret_cast<char*>(sof), 5)) return std::nullopt;
            return metrics::ImageSize{static_cast<int>(BigEndian(&sof[3], 2)),
                                      static_cast<int>(BigEndian(&sof[1], 2))};
        }
        in.seekg(length - 2, std::ios::cur);
    }
    return std::nullopt;
}

}  // namespace

metrics::ImageSize ReadImageSize(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string() + ": cannot open image");
    std::optional<metrics::ImageSize> size = PngSize(in);
    if (!size) {
        in.clear();
        size = JpegSize(in);
    }
    if (!size) {
        cv::Mat image;
        try {
            image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
        } catch (const cv::Exception&) {
            // not an image OpenCV reads either: reported below
        }
        if (!image.empty()) size = metrics::ImageSize{image.cols, image.rows};
    }
    if (!size || !size->Known())
        throw Error(path.string() + ": cannot read the image size (not a PNG or JPEG image?)");
    return *size;
}

}  // namespace rgbdbench::harness
