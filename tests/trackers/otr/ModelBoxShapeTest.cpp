// box_from_model "shape": the filter's box corrected per axis by the model projection's change
// since a reference frame, against the filter's own scale change (ModelBoxShape.h).
#include "ModelBoxShape.h"

#include <gtest/gtest.h>

namespace rgbdbench::otr {
namespace {

TEST(ModelBoxShape, OnlyTheProjectionsChangeAgainstTheFiltersScaleCounts) {
    ModelBoxShape shape;
    shape.Reset();
    EXPECT_DOUBLE_EQ(shape.WidthFactor(), 1.0);
    // The reference: a projection box 30% larger than the object changes nothing.
    shape.Observe(130, 65, 1.0);
    EXPECT_DOUBLE_EQ(shape.WidthFactor(), 1.0);
    EXPECT_DOUBLE_EQ(shape.HeightFactor(), 1.0);
    // The target turns: its projection narrows to half, the filter's scale stays.
    shape.Observe(65, 65, 1.0);
    EXPECT_DOUBLE_EQ(shape.WidthFactor(), 0.5);
    EXPECT_DOUBLE_EQ(shape.HeightFactor(), 1.0);
    // Then it comes twice as near: projection and filter both double, the shape holds.
    shape.Observe(130, 130, 2.0);
    EXPECT_DOUBLE_EQ(shape.WidthFactor(), 0.5);
    EXPECT_DOUBLE_EQ(shape.HeightFactor(), 1.0);
}

TEST(ModelBoxShape, ARebaseKeepsTheCorrectionAndContinuesFromTheNewReference) {
    ModelBoxShape shape;
    shape.Observe(100, 100, 1.0);
    shape.Observe(50, 100, 1.0);
    ASSERT_DOUBLE_EQ(shape.WidthFactor(), 0.5);
    shape.Rebase();  // a restarted model, another size: no jump
    shape.Observe(300, 80, 1.5);
    EXPECT_DOUBLE_EQ(shape.WidthFactor(), 0.5);
    EXPECT_DOUBLE_EQ(shape.HeightFactor(), 1.0);
    shape.Observe(150, 80, 1.5);
    EXPECT_DOUBLE_EQ(shape.WidthFactor(), 0.25);
    shape.Reset();
    EXPECT_DOUBLE_EQ(shape.WidthFactor(), 1.0);
    shape.Observe(10, 10, 1.0);  // Reset also drops the reference
    EXPECT_DOUBLE_EQ(shape.WidthFactor(), 1.0);
}

TEST(ModelBoxShape, TheCorrectionIsBoundedAndInvalidObservationsAreIgnored) {
    ModelBoxShape shape(4.0);
    shape.Observe(100, 100, 1.0);
    shape.Observe(1000, 5, 1.0);
    EXPECT_DOUBLE_EQ(shape.WidthFactor(), 4.0);
    EXPECT_DOUBLE_EQ(shape.HeightFactor(), 0.25);
    shape.Observe(0, 100, 1.0);
    shape.Observe(100, 100, 0.0);
    EXPECT_DOUBLE_EQ(shape.WidthFactor(), 4.0);
    EXPECT_DOUBLE_EQ(shape.HeightFactor(), 0.25);
}

}  // namespace
}  // namespace rgbdbench::otr
