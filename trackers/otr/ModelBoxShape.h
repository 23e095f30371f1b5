// box_from_model "shape" (ours, issue 12): the reported box's per-axis correction from the
// pre-image. The filter's box keeps the first box's aspect and follows the target's scale; the
// model's projection box follows its shape but is larger than the object (the projection's
// dilation, surfels at the outline). So only the projection's change counts: its width and
// height since a reference frame, each divided by the filter's own scale change over the same
// frames, multiply the filter's box. A constant excess of the projection cancels, and where
// the target only moves nearer or farther the correction stays 1.
#pragma once

namespace rgbdbench::otr {

class ModelBoxShape {
public:
    // Each axis' correction stays within [1 / max_change, max_change]; max_change >= 1.
    explicit ModelBoxShape(double max_change = 4.0);  // box_shape_max_change

    // At Init: the correction is 1 and the next observation is the reference.
    void Reset();
    // The model was started again or the target found again: the next observation is the new
    // reference, and the correction holds until then and continues from it.
    void Rebase() { has_reference_ = false; }
    // A usable projection this frame: its box's width and height (> 0, px) and the filter's
    // scale (> 0) for the box reported this frame.
    void Observe(double width, double height, double filter_scale);

    double WidthFactor() const { return width_factor_; }
    double HeightFactor() const { return height_factor_; }

private:
    double max_change_;
    bool has_reference_ = false;
    double ref_width_ = 0, ref_height_ = 0, ref_scale_ = 1;
    double ref_width_factor_ = 1, ref_height_factor_ = 1;  // the correction at the reference
    double width_factor_ = 1, height_factor_ = 1;
};

}  // namespace rgbdbench::otr
