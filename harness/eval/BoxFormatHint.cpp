#include "harness/eval/BoxFormatHint.h"

#include <cstdio>

#include "metrics/Overlap.h"

namespace rgbdbench::harness {

namespace {

const char* FormatName(BoxFormat format) {
    return format == BoxFormat::kXYWH ? "xywh" : "x1y1x2y2";
}

}  // namespace

metrics::MaybeBox ReadInOtherFormat(const metrics::Box& box, BoxFormat format) {
    metrics::Box other;
    if (format == BoxFormat::kXYWH) {  // the numbers were x1, y1, x2, y2
        other = {box.x, box.y, box.w - box.x, box.h - box.y};
    } else {  // the numbers were x, y, w, h: x2 = x1 + w was read as w
        other = {box.x, box.y, box.x + box.w, box.y + box.h};
    }
    if (other.w < 0 || other.h < 0) return std::nullopt;
    return other;
}

std::string BoxFormatHint(const std::string& tracker, const std::vector<ReadBoxes>& sequences,
                          BoxFormat format) {
    double as_read = 0, other = 0;
    long frames = 0;
    for (const ReadBoxes& s : sequences) {
        for (size_t i = 0; i < s.boxes->size() && i < s.ground_truth->size(); ++i) {
            const metrics::MaybeBox& box = (*s.boxes)[i];
            const metrics::MaybeBox& truth = (*s.ground_truth)[i];
            if (!metrics::IsPresent(box)) continue;
            const metrics::MaybeBox reread = ReadInOtherFormat(*box, format);
            if (!reread) return "";  // invalid in the other format: it is not that format
            if (!metrics::IsPresent(truth)) continue;
            as_read += metrics::ComputeIoU(*truth, *box, metrics::PixelConvention::kContinuous);
            other += metrics::ComputeIoU(*truth, *reread, metrics::PixelConvention::kContinuous);
            ++frames;
        }
    }
    if (frames == 0) return "";
    as_read /= static_cast<double>(frames);
    other /= static_cast<double>(frames);
    if (!(other >= 0.3 && other >= 2 * as_read + 0.1)) return "";
    const BoxFormat flipped = format == BoxFormat::kXYWH ? BoxFormat::kX1Y1X2Y2 : BoxFormat::kXYWH;
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, "mean overlap %.3f as %s, %.3f as %s", as_read,
                  FormatName(format), other, FormatName(flipped));
    return tracker + ": its boxes were read as " + FormatName(format) +
           " but fit the ground truth "
           "far better as " +
           FormatName(flipped) + " (" + numbers + "): if the files hold " +
           (flipped == BoxFormat::kXYWH ? "x,y,w,h" : "x1,y1,x2,y2") + ", give --result-format " +
           FormatName(flipped);
}

}  // namespace rgbdbench::harness
