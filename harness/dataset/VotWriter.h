// Writing loaded sequences in the VOT toolkit's layout (VotDataset.h), so that the VOT toolkit,
// pytracking and our own VOT loader read them, and the same frames give the same scores in
// either layout:
//   <out>/list.txt, <out>/<seq>/sequence, color/%08d.{png,jpg}, depth/%08d.png,
//   groundtruth.txt, <category>.tag (and every frame tag of a VOT source)
// Colour files are copied byte for byte when every frame is a .png (or every frame a .jpg) and
// re-encoded as PNG otherwise; depth in plain millimetres is copied, PTB's bit-rotated depth
// decoded and written as 16-bit PNG. Frames a PTB frame list repeats are written once per frame.
// Ground truth is written as x,y,w,h with every digit of the double; the sequence file carries
// length, width, height and our `intrinsics=fx,fy,cx,cy` (the toolkit ignores unknown keys).
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

// Writes `sequences` into `out`, which must not exist or be an empty folder (nothing is ever
// overwritten): everything goes into a temporary sibling folder, renamed to `out` at the end,
// so an interrupted conversion leaves no half dataset. Throws Error naming the sequence for one
// without ground truth (VOT has no other place for the initial box), one whose initial box is
// not its first ground-truth box, or a category that is not a file name; and naming the file
// for a frame that cannot be read or written. Progress goes to `log`.
void WriteVotDataset(const std::vector<Sequence>& sequences, const std::filesystem::path& out,
                     std::ostream& log);

}  // namespace rgbdbench::harness
