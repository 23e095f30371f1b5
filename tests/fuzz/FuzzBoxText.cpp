// Ground-truth and result box files (ReadBoxText) in both formats and options.
#include "FuzzTarget.h"
#include "harness/dataset/BoxFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace rgbdbench::harness;
    return rgbdbench::fuzz::RunParser(data, size, [](const std::string& text) {
        for (BoxFormat format : {BoxFormat::kXYWH, BoxFormat::kX1Y1X2Y2}) {
            for (bool zero_absent : {false, true}) {
                try {
                    BoxFileOptions options{format, true, zero_absent};
                    const auto boxes = ReadBoxText(text, options, "fuzz.txt");
                    for (const auto& box : boxes)
                        if (box && (!(box->w >= 0) || !(box->h >= 0)))
                            __builtin_trap();  // invariant
                } catch (const Error&) {
                }
            }
        }
    });
}
