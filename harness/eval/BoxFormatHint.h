// Telling a user that a folder of tracker results is probably read in the wrong box format:
// corner files (x1,y1,x2,y2) read as x,y,w,h still parse, but score near zero (AUC 0.087 for
// released results), and nothing else would say why.
#pragma once

#include <string>
#include <vector>

#include "harness/dataset/BoxFile.h"
#include "metrics/Box.h"

namespace rgbdbench::harness {

// One sequence's ground truth and the tracker's boxes as read in `format`.
struct ReadBoxes {
    const std::vector<metrics::MaybeBox>* ground_truth;
    const std::vector<metrics::MaybeBox>* boxes;
};

// The same numbers read in the other format (x,y,w,h <-> x1,y1,x2,y2); nullopt for a box that
// would have a negative size there.
metrics::MaybeBox ReadInOtherFormat(const metrics::Box& box, BoxFormat format);

// "" unless the boxes, read in the other format, are all valid there and overlap the ground
// truth clearly better (mean IoU over frames where both have a box at least 0.3 and at least
// twice as high plus 0.1); then a note naming the tracker, both mean overlaps and the option
// (--result-format) that reads them the other way.
std::string BoxFormatHint(const std::string& tracker, const std::vector<ReadBoxes>& sequences,
                          BoxFormat format);

}  // namespace rgbdbench::harness
