// Occluder cue (ours; depth's answer to "is something in front of the target?"): the fraction
// of the target's box whose depth is nearer than the target's reference depth by more than a
// margin. The reference is the median depth of the target's segmented pixels (or of the box's
// central part), refreshed on frames where the target is seen with nothing in front of it;
// while it is not refreshed (the target hidden, lost or covered) the margin grows per frame,
// since the target may have come nearer meanwhile. A target approaching the camera moves its
// own reference along (a few cm per frame), so only a surface that appears in front of it
// fires the cue. The same reference and margin also say where the target cannot be: a place
// farther than the reference by more than the margin is behind it (Behind, the re-detection's
// depth gate, FrameVerdict.h).
//
// Depth images are CV_16UC1 in mm, 0 = missing; boxes in the same image's pixels. Missing
// depth (0, or below min_depth_mm) is never in front and never the reference.
#pragma once

#include <opencv2/core.hpp>
#include <optional>

namespace rgbdbench::otr {

struct OccluderOptions {
    float margin_mm = 200.0f;         // nearer than the reference by more than this: in front
    float margin_growth_mm = 30.0f;   // added to the margin per frame without a refresh
    float reference_fraction = 0.5f;  // the reference's region: the box's centre, this side
    float min_depth_mm = 100.0f;
};

class OccluderCue {
public:
    explicit OccluderCue(OccluderOptions options = {});

    // Starts from the box's depth (no reference without valid depth: the cue stays 0).
    void Reset(const cv::Mat& depth, const cv::Rect2f& box);
    // The fraction of box's area in front of the target, in [0, 1].
    float Measure(const cv::Mat& depth, const cv::Rect2f& box) const;
    // Whether box's centre (the reference's region) lies farther than the reference by more
    // than the margin, grown as Measure's while stale: a place behind where the target can be.
    // False without a reference or without depth there. With a mask (CV_8U of depth's size,
    // nonzero = target) that has depth inside the box, the place's depth is the median over
    // those pixels instead, as Advance takes the reference.
    bool Behind(const cv::Mat& depth, const cv::Rect2f& box, const cv::Mat& mask = cv::Mat()) const;
    // Ends a frame: refresh (the target seen at box with nothing in front) takes the reference
    // from there, from the pixels of mask (CV_8U of depth's size, nonzero = target) inside
    // the box when it has any, else from the box's centre; otherwise the reference grows one
    // frame older. The reference is a depth, so these may be in any pixel frame (a patch's).
    void Advance(const cv::Mat& depth, const cv::Rect2f& box, bool refresh,
                 const cv::Mat& mask = cv::Mat());

    // Whether the place (its depth read as Behind reads it) lies within margin_mm of the
    // reference, nearer or farther: the base margin, not grown while stale, so that after a
    // long loss it still means "at the target's depth". False without a reference or depth.
    bool AtReferenceDepth(const cv::Mat& depth, const cv::Rect2f& box,
                          const cv::Mat& mask = cv::Mat()) const;
    // The target's followed depth: where its depth has been followed to step by step. It starts
    // as the reference and is set with it (Reset, a refreshing Advance); Follow, on a tracked
    // frame whose place (its depth read as Behind reads it) lies within reach, moves it there.
    // Within reach: within tolerance_mm of the followed depth, nearer or farther, plus
    // growth_mm per frame on which it did not move (how far the target may have gone
    // meanwhile). A target that comes nearer, tips or turns a few cm per frame carries it along,
    // however far it goes while a cue fires and the reference is not refreshed; a surface that
    // appears in front of the target, a step out of reach, does not; but since the reach grows
    // on every frame it does not move, a surface that stays in the box is taken after
    // (step - tolerance) / growth frames (7 for a 125 mm step at 60 + 10 mm), so the rules it
    // serves (the failed-fit loss, the recovery at the target's depth) have those frames to
    // act. The tracker calls Follow on every frame while a rule reads the reach
    // (ReadsTheTargetsReach), before Advance, which ends the frame; WithinReach means what it
    // says only then. It never starts a followed depth: without one (no depth at Reset) only a
    // refresh does. After a re-detection that is not confident the followed depth is still the
    // one from before the loss.
    void Follow(const cv::Mat& depth, const cv::Rect2f& box, const cv::Mat& mask, bool tracked,
                float tolerance_mm, float growth_mm);
    // Whether the place lies within reach of the followed depth (as Follow reads it). True
    // without a followed depth or without depth there: depth cannot tell. (Reset takes the
    // box centre's depth, so for a thin target the first followed depth may be the background
    // until the first refresh.)
    bool WithinReach(const cv::Mat& depth, const cv::Rect2f& box, const cv::Mat& mask,
                     float tolerance_mm, float growth_mm) const;

    std::optional<float> ReferenceMm() const { return reference_mm_; }
    int StaleFrames() const { return stale_frames_; }

private:
    float MarginMm() const;
    // The reach of Follow and WithinReach: the tolerance grown per frame since the followed
    // depth last moved (as MarginMm grows the margin while the reference is stale).
    float ReachMm(float tolerance_mm, float growth_mm) const;
    // The place's depth: the median over mask's pixels in box when it has any, else the box
    // centre's (nullopt without depth there).
    std::optional<float> PlaceDepthMm(const cv::Mat& depth, const cv::Rect2f& box,
                                      const cv::Mat& mask) const;
    std::optional<float> CentreDepthMm(const cv::Mat& depth, const cv::Rect2f& box) const;

    OccluderOptions options_;
    std::optional<float> reference_mm_;
    int stale_frames_ = 0;
    std::optional<float> followed_mm_;  // see Follow
    int unfollowed_frames_ = 0;         // frames since it last moved
};

}  // namespace rgbdbench::otr
