// PTB frames.json (ParsePtbFramesJson).
#include "FuzzTarget.h"
#include "harness/dataset/PtbDataset.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace rgbdbench::harness;
    return rgbdbench::fuzz::RunParser(data, size, [](const std::string& text) {
        const PtbFrameList list = ParsePtbFramesJson(text, "frames.json");
        if (list.image_id.size() != list.depth_id.size() || list.image_id.empty()) __builtin_trap();
        if (!(list.intrinsics.fx > 0)) __builtin_trap();
    });
}
