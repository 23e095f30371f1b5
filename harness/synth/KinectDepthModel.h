// A Kinect v1 depth sensor model applied to the renderer's exact metric depth: axial noise
// growing with z^2 (Nguyen, Izadi & Lovell, 3DIMPVT 2012: sigma_z = a + b (z - z0)^2), 1 mm
// quantisation, missing pixels along depth discontinuities, random dropouts and a range limit.
#pragma once

#include <opencv2/core.hpp>
#include <random>

namespace rgbdbench::synth {

struct KinectDepthParams {
    double noise_a_m = 0.0012;  // axial noise sigma at z0; 0 with noise_b_m = 0: no noise
    double noise_b_m = 0.0019;  // growth of sigma with (z - z0)^2, per m^2
    double noise_z0_m = 0.4;
    double min_range_m = 0.5;         // nearer than this: missing (0)
    double max_range_m = 4.5;         // farther than this: missing (0)
    double edge_jump_m = 0.06;        // a pixel whose 4-neighbour is this much farther...
    int edge_band_px = 1;             // ...is missing, together with this many pixels around it
    double dropout_fraction = 0.004;  // isolated pixels missing at random
};

// No noise, no edge loss, no dropouts, no range limit: depth = round(z in mm), 0 = nothing.
KinectDepthParams ExactDepthParams();

// depth_m: CV_32FC1 metres (0 = nothing). Returns CV_16UC1 millimetres, 0 = missing.
cv::Mat ApplyKinectDepthModel(const cv::Mat& depth_m, const KinectDepthParams& params,
                              std::mt19937& rng);

}  // namespace rgbdbench::synth
