#include <gtest/gtest.h>

#include "harness/synth/KinectDepthModel.h"

namespace rgbdbench::synth {
namespace {

double NoiseSigmaMm(double z_m) {
    std::mt19937 rng(3);
    KinectDepthParams params;
    params.dropout_fraction = 0;
    const cv::Mat depth(200, 200, CV_32FC1, cv::Scalar(z_m));
    const cv::Mat mm = ApplyKinectDepthModel(depth, params, rng);
    cv::Mat error;
    mm.convertTo(error, CV_64F);
    error -= z_m * 1000.0;
    cv::Scalar mean, sd;
    cv::meanStdDev(error, mean, sd);
    EXPECT_NEAR(mean[0], 0.0, 0.5);
    return sd[0];
}

TEST(KinectDepthModel, AxialNoiseGrowsWithTheSquareOfDepth) {
    const KinectDepthParams p;
    for (double z : {1.0, 2.0, 3.5}) {
        const double expected_mm =
            1000 * (p.noise_a_m + p.noise_b_m * (z - p.noise_z0_m) * (z - p.noise_z0_m));
        EXPECT_NEAR(NoiseSigmaMm(z), expected_mm, 0.1 * expected_mm + 0.3) << z;
    }
}

TEST(KinectDepthModel, RangeLimitEdgesAndDropouts) {
    std::mt19937 rng(5);
    KinectDepthParams p;
    cv::Mat depth(100, 100, CV_32FC1, cv::Scalar(2.0));
    depth(cv::Rect(0, 0, 10, 100)).setTo(5.0);   // beyond range
    depth(cv::Rect(10, 0, 10, 100)).setTo(0.3);  // too near
    depth(cv::Rect(50, 0, 50, 100)).setTo(1.0);  // a step at x = 50
    const cv::Mat mm = ApplyKinectDepthModel(depth, p, rng);
    EXPECT_EQ(cv::countNonZero(mm(cv::Rect(0, 0, 20, 100))), 0);
    EXPECT_EQ(cv::countNonZero(mm(cv::Rect(49, 0, 2, 100))), 0);      // the step's both sides
    EXPECT_GT(cv::countNonZero(mm(cv::Rect(60, 0, 30, 100))), 2900);  // mostly valid
    const cv::Mat flat(200, 200, CV_32FC1, cv::Scalar(2.0));
    const int dropped = 200 * 200 - cv::countNonZero(ApplyKinectDepthModel(flat, p, rng));
    EXPECT_GT(dropped, p.dropout_fraction * 40000 / 2);
    EXPECT_LT(dropped, p.dropout_fraction * 40000 * 2);
}

TEST(KinectDepthModel, ExactParamsRoundToMillimetres) {
    std::mt19937 rng(1);
    cv::Mat depth(2, 2, CV_32FC1);
    depth.at<float>(0, 0) = 1.2344f;
    depth.at<float>(0, 1) = 1.2346f;
    depth.at<float>(1, 0) = 0.0f;
    depth.at<float>(1, 1) = 7.5f;
    const cv::Mat mm = ApplyKinectDepthModel(depth, ExactDepthParams(), rng);
    EXPECT_EQ(mm.at<uint16_t>(0, 0), 1234);
    EXPECT_EQ(mm.at<uint16_t>(0, 1), 1235);
    EXPECT_EQ(mm.at<uint16_t>(1, 0), 0);
    EXPECT_EQ(mm.at<uint16_t>(1, 1), 7500);
}

}  // namespace
}  // namespace rgbdbench::synth
