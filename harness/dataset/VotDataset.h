// The VOT toolkit's dataset layout (vot/dataset/common.py), as CDTB, VOT-RGBD 2019-2022 and
// DepthTrack ship it:
//   <root>/list.txt                 sequence names, one per line (optional)
//   <seq>/sequence                  key=value lines: channels.color=color/%08d.jpg,
//                                   channels.depth=depth/%08d.png, length, width, height, ...
//   <seq>/groundtruth.txt           one region per frame (VotRegion.h)
//   <seq>/<tag>.tag, <tag>.label    one 0/1 line per frame
//   <seq>/color/00000001.jpg ...    frames numbered from 1; depth 16-bit PNG in millimetres
// A sequence folder without a `sequence` file but with color/ and groundtruth.txt (DepthTrack
// as its own release ships it) reads as channels color/%08d.jpg (or .png) and depth/%08d.png.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "harness/dataset/DatasetOptions.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

// True if the folder looks like one VOT sequence: a `sequence` file, or color/ and
// groundtruth.txt.
bool IsVotSequence(const std::filesystem::path& folder);

// The names in <root>/list.txt in file order (blank lines skipped), or nullopt when there is no
// list.txt. Throws Error naming list.txt and the line for a name listed twice or one whose
// folder is missing.
std::optional<std::vector<std::string>> ReadVotSequenceList(const std::filesystem::path& root);

// Expands a channel pattern: exactly one integer conversion (%d, %8d, %08d), %% for a
// percent sign. Throws Error prefixed by `where` for any other pattern.
std::string ExpandFramePattern(const std::string& pattern, long frame, const std::string& where);

// Reads one sequence:
//  - channels as written in `sequence` (relative to the folder; a pattern without an extension
//    is a folder of %08d.jpg files; extensions .jpg and .png, as the toolkit);
//  - `length` frames when given (every file must exist), else frames 1, 2, ... while the colour
//    file exists; colour and depth must have as many frames;
//  - ground truth from `groundtruth` (default groundtruth.txt): polygons and masks by their
//    bounds, special codes and NaN rows absent; fewer rows than frames are padded with absent
//    frames as the toolkit does (and the sequence's ground_truth_note says so); more rows, or
//    an absent first row, are errors;
//  - *.tag / *.label files as frame_tags and categories (lines "1" set, "0" or empty unset);
//  - intrinsics: options.intrinsics, else the `intrinsics=fx,fy,cx,cy` key (ours; the toolkit
//    ignores it), else kDefaultIntrinsics; depth in millimetres;
//  - image size: `width` and `height`, else the first colour frame's.
// Throws Error naming the file (and line) for anything malformed or missing; multi-object
// sequences (groundtruth_<id>.txt) are refused.
Sequence LoadVotSequence(const std::filesystem::path& folder, const DatasetOptions& options);

}  // namespace rgbdbench::harness
