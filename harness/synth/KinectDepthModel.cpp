#include "harness/synth/KinectDepthModel.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace rgbdbench::synth {

KinectDepthParams ExactDepthParams() {
    KinectDepthParams p;
    p.noise_a_m = 0;
    p.noise_b_m = 0;
    p.min_range_m = 0;
    p.max_range_m = 65.535;
    p.edge_jump_m = 0;
    p.edge_band_px = 0;
    p.dropout_fraction = 0;
    return p;
}

cv::Mat ApplyKinectDepthModel(const cv::Mat& depth_m, const KinectDepthParams& params,
                              std::mt19937& rng) {
    CV_Assert(depth_m.type() == CV_32FC1);
    cv::Mat missing(depth_m.size(), CV_8UC1, cv::Scalar(0));
    if (params.edge_jump_m > 0) {
        // A pixel next to a jump: its 4-neighbourhood's max or min differs by more than the jump.
        const cv::Mat cross = cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3));
        cv::Mat high, low, up, down;
        cv::dilate(depth_m, high, cross, {-1, -1}, 1, cv::BORDER_REPLICATE);
        cv::erode(depth_m, low, cross, {-1, -1}, 1, cv::BORDER_REPLICATE);
        cv::compare(high - depth_m, params.edge_jump_m, up, cv::CMP_GT);
        cv::compare(depth_m - low, params.edge_jump_m, down, cv::CMP_GT);
        missing = up | down;
        if (params.edge_band_px > 0)
            cv::dilate(missing, missing,
                       cv::getStructuringElement(
                           cv::MORPH_ELLIPSE,
                           cv::Size(2 * params.edge_band_px + 1, 2 * params.edge_band_px + 1)));
    }
    // OpenCV's generator seeded from ours: the draws do not depend on the scene content.
    cv::RNG cv_rng((static_cast<uint64_t>(rng()) << 32) | rng());
    cv::Mat z = depth_m.clone();
    if (params.noise_a_m > 0 || params.noise_b_m > 0) {
        cv::Mat noise(depth_m.size(), CV_32FC1), offset, sigma;
        cv_rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
        offset = depth_m - params.noise_z0_m;
        sigma = params.noise_a_m + params.noise_b_m * offset.mul(offset);
        z += sigma.mul(noise);
    }
    if (params.dropout_fraction > 0) {
        cv::Mat draw(depth_m.size(), CV_32FC1), dropped;
        cv_rng.fill(draw, cv::RNG::UNIFORM, 0.0, 1.0);
        cv::compare(draw, params.dropout_fraction, dropped, cv::CMP_LT);
        missing |= dropped;
    }
    cv::Mat out_of_range;
    cv::Mat nothing = depth_m <= 0;
    out_of_range = (depth_m < params.min_range_m) | (depth_m > params.max_range_m);
    missing |= nothing | out_of_range;
    cv::Mat mm;
    z.convertTo(mm, CV_16UC1, 1000.0);  // rounds to the nearest mm, saturates at 0 and 65535
    mm.setTo(0, missing);
    return mm;
}

}  // namespace rgbdbench::synth
