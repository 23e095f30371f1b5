#include "ColorNames.h"

#include <iterator>

namespace rgbdbench::otr {

// Defined in the source the build generates from data/colornames/w2crs.txt
// (trackers/otr/EmbedColorNames.cpp).
extern const float kEmbeddedColorNames[ColorNamesTable::kRows * ColorNamesTable::kNames];

std::shared_ptr<const ColorNamesTable> ColorNamesTable::Embedded() {
    static const std::shared_ptr<const ColorNamesTable> table = [] {
        auto t = std::make_shared<ColorNamesTable>();
        t->values_.assign(std::begin(kEmbeddedColorNames), std::end(kEmbeddedColorNames));
        return std::shared_ptr<const ColorNamesTable>(std::move(t));
    }();
    return table;
}

}  // namespace rgbdbench::otr
