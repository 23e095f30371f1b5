// Pre-processing of a tilted plane: vertices back-project to the plane, normals are the plane's
// and face the camera on every level (with our normals and with PCL's), masked-out pixels stay
// empty, the crop keeps its camera.
#include "preimage/DepthPreprocessing.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rgbdbench::preimage {
namespace {

// The plane n . X = d seen by camera, depth in mm (CV_16U) over size.
cv::Mat PlaneDepth(const PinholeCamera& cam, cv::Size size, const Eigen::Vector3f& n, float d) {
    cv::Mat depth(size, CV_16U);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const Eigen::Vector3f ray((x - cam.cx) / cam.fx, (y - cam.cy) / cam.fy, 1.0f);
            depth.at<uint16_t>(y, x) = static_cast<uint16_t>(std::lround(1000 * d / n.dot(ray)));
        }
    return depth;
}

class DepthPreprocessingTest : public ::testing::TestWithParam<NormalBackend> {};

TEST_P(DepthPreprocessingTest, ATiltedPlaneGivesItsNormalOnEveryLevel) {
    const PinholeCamera cam{300, 300, 159.5f, 119.5f};
    const cv::Size size(320, 240);
    const Eigen::Vector3f n = Eigen::Vector3f(0.3f, -0.2f, -1.0f).normalized();  // faces the camera
    const float d = -n.dot(Eigen::Vector3f(0, 0, 1.2f));  // -n . X = d through (0, 0, 1.2)
    const cv::Mat depth = PlaneDepth(cam, size, -n, d);
    const cv::Mat rgb(size, CV_8UC3, cv::Scalar(100, 150, 200));
    cv::Mat mask = cv::Mat::zeros(size, CV_8U);
    mask(cv::Rect(100, 60, 120, 100)).setTo(255);
    DepthPreprocessingOptions o;
    o.normal_backend = GetParam();
    const FramePyramid p = PreprocessDepth(depth, rgb, mask, cam, cv::Rect(90, 50, 141, 121), o);
    ASSERT_EQ(p.levels.size(), 3u);
    EXPECT_EQ(p.roi, cv::Rect(90, 50, 140, 120));  // a multiple of 4
    for (size_t level = 0; level < p.levels.size(); ++level) {
        const FrameLevel& f = p.levels[level];
        int valid = 0;
        for (int y = 0; y < f.vertices.rows; ++y)
            for (int x = 0; x < f.vertices.cols; ++x) {
                const cv::Vec3f nv = f.normals(y, x);
                if (nv == cv::Vec3f(0, 0, 0)) continue;
                ++valid;
                const Eigen::Vector3f v(f.vertices(y, x)[0], f.vertices(y, x)[1],
                                        f.vertices(y, x)[2]);
                const Eigen::Vector3f ne(nv[0], nv[1], nv[2]);
                ASSERT_NEAR(ne.norm(), 1.0f, 1e-4f);
                ASSERT_LT(ne.dot(v), 0.0f);                                  // faces the camera
                ASSERT_GT(ne.dot(n), std::cos(3.0f * M_PI / 180)) << level;  // the plane's normal
                ASSERT_NEAR(-n.dot(v), d, 0.003f);                           // on the plane
                // The vertex projects back onto its own pixel.
                const Eigen::Vector2f uv = f.camera.Project(v);
                ASSERT_NEAR(uv.x(), x, 0.6f);
                ASSERT_NEAR(uv.y(), y, 0.6f);
            }
        // PCL gives no normal within its smoothing window of the mask's border (wider, in
        // pixels of the level, on coarser levels).
        const double share = GetParam() == NormalBackend::kCentralDifferences ? 0.7 : 0.4;
        EXPECT_GT(valid, share * (120 >> level) * (100 >> level)) << level;
        // Only masked pixels: nothing in the crop's left 10 columns (outside the mask).
        for (int y = 0; y < f.vertices.rows; ++y)
            for (int x = 0; x < (8 >> level); ++x) ASSERT_EQ(f.vertices(y, x)[2], 0.0f);
    }
}

INSTANTIATE_TEST_SUITE_P(Normals, DepthPreprocessingTest,
                         ::testing::Values(NormalBackend::kCentralDifferences,
                                           NormalBackend::kPclIntegralImage),
                         [](const auto& info) {
                             return info.param == NormalBackend::kCentralDifferences
                                        ? "CentralDifferences"
                                        : "PclIntegralImage";
                         });

TEST(DepthPreprocessing, RejectsMismatchedImages) {
    const PinholeCamera cam{300, 300, 160, 120};
    EXPECT_THROW(PreprocessDepth(cv::Mat(10, 10, CV_16U), cv::Mat(12, 10, CV_8UC3), cv::Mat(), cam,
                                 cv::Rect(0, 0, 10, 10), {}),
                 std::invalid_argument);
    EXPECT_THROW(PreprocessDepth(cv::Mat(10, 10, CV_32F), cv::Mat(10, 10, CV_8UC3), cv::Mat(), cam,
                                 cv::Rect(0, 0, 10, 10), {}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace rgbdbench::preimage
