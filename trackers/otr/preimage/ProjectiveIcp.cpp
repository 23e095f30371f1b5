#include "ProjectiveIcp.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "ModelRendering.h"

namespace rgbdbench::preimage {

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// Central-difference gradient of the rendered intensity where both neighbours were drawn.
bool IntensityGradient(const ModelView& view, int x, int y, Eigen::Vector2f& g) {
    if (x < 1 || y < 1 || x + 1 >= view.index.cols || y + 1 >= view.index.rows) return false;
    if (view.index(y, x - 1) < 0 || view.index(y, x + 1) < 0 || view.index(y - 1, x) < 0 ||
        view.index(y + 1, x) < 0)
        return false;
    g = {0.5f * (view.intensity(y, x + 1) - view.intensity(y, x - 1)),
         0.5f * (view.intensity(y + 1, x) - view.intensity(y - 1, x))};
    return true;
}

// exp of a small twist (translation, rotation vector) as an isometry.
Eigen::Isometry3f Exp(const Vector6& xi) {
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    const Eigen::Vector3f w = xi.tail<3>().cast<float>();
    const float angle = w.norm();
    if (angle > 0) T.linear() = Eigen::AngleAxisf(angle, w / angle).toRotationMatrix();
    T.translation() = xi.head<3>().cast<float>();
    return T;
}

// The twist xi with Exp(xi) = T (the inverse of Exp).
Vector6 Log(const Eigen::Isometry3f& T) {
    const Eigen::AngleAxisf aa(T.linear());
    Vector6 xi;
    xi.head<3>() = T.translation().cast<double>();
    xi.tail<3>() = (aa.angle() * aa.axis()).cast<double>();
    return xi;
}

struct Accumulated {
    Matrix6 A = Matrix6::Zero();
    Vector6 b = Vector6::Zero();
    double geometric_sq = 0;
    Eigen::Vector3d point_sum = Eigen::Vector3d::Zero();  // of the geometric inliers
    double point_sq_sum = 0;                              // of their squared norms
    double photometric_sum = 0;  // of I_model - I_frame over the photometric pairs
    int inliers = 0, associated = 0, photometric_pairs = 0;
};

// The step along the directions the data constrains. A plane constrains only 3 of the 6
// degrees of freedom; LDLT would still return a step in the other 3, driven by noise, and the
// model slides over the face. The twist is judged in coordinates where its parts are alike:
// translation of the inliers' centroid c and rotation about c, scaled by the inliers' RMS
// distance rho from c (so both are metres of motion over the object). About the camera's
// origin, as the system is built, a rotation of a small far object is mostly a translation,
// and every rotation would look weak. Directions whose eigenvalue is below ratio * the largest
// keep the prediction (the 2D tracker's position, the previous rotation) instead, or move by
// their part of to_prior (the twist from the current pose to a prior pose) when one is given.
Vector6 ConstrainedStep(const Accumulated& acc, double ratio, const Vector6* to_prior) {
    if (ratio <= 0) return acc.A.ldlt().solve(-acc.b);
    const double n = std::max(1, acc.inliers);
    const Eigen::Vector3d c = acc.point_sum / n;
    const double rho = std::sqrt(std::max(1e-6, acc.point_sq_sum / n - c.squaredNorm()));
    // xi = T xi' with xi' = (translation at c, rotation * rho): t = v + c x w, w = w' / rho.
    Matrix6 T = Matrix6::Zero();
    T.topLeftCorner<3, 3>().setIdentity();
    T.topRightCorner<3, 3>() << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
    T.topRightCorner<3, 3>() /= rho;
    T.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() / rho;
    const Matrix6 A = T.transpose() * acc.A * T;
    const Vector6 b = T.transpose() * acc.b;
    const Eigen::SelfAdjointEigenSolver<Matrix6> eig(A);
    const Vector6 lambda = eig.eigenvalues();
    const double floor = ratio * lambda.maxCoeff();
    // to_prior in the scaled coordinates: T^-1 (T is block upper triangular).
    Vector6 prior = Vector6::Zero();
    if (to_prior != nullptr) {
        prior.tail<3>() = rho * to_prior->tail<3>();
        prior.head<3>() = to_prior->head<3>() - T.topRightCorner<3, 3>() * prior.tail<3>();
    }
    Vector6 step = Vector6::Zero();
    for (int i = 0; i < 6; ++i) {
        const Vector6 v = eig.eigenvectors().col(i);
        if (lambda(i) > floor) step -= v * (v.dot(b) / lambda(i));
        else step += v * v.dot(prior);
    }
    return T * step;
}

// One association pass: every stride-th pixel of the frame level, moved by inc, is looked up
// in the model's view; inliers add their point-to-plane (and photometric) rows.
Accumulated Accumulate(const FrameLevel& f, const ModelView& view, const Eigen::Isometry3f& inc,
                       int stride, const IcpOptions& o, double brightness_offset) {
    const float cos_max = std::cos(o.max_normal_angle_deg * static_cast<float>(M_PI) / 180.0f);
    const float max_d2 = o.max_distance_m * o.max_distance_m;
    const double wg2 = static_cast<double>(o.geometric_weight) * o.geometric_weight;
    Accumulated acc;
    const Eigen::Matrix3f R = inc.linear();
    const Eigen::Vector3f t = inc.translation();
    for (int y = 0; y < f.vertices.rows; y += stride) {
        const cv::Vec3f* vrow = f.vertices[y];
        const cv::Vec3f* nrow = f.normals[y];
        for (int x = 0; x < f.vertices.cols; x += stride) {
            const cv::Vec3f& nv = nrow[x];
            if (nv[0] == 0 && nv[1] == 0 && nv[2] == 0) continue;
            const Eigen::Vector3f p = R * Eigen::Vector3f(vrow[x][0], vrow[x][1], vrow[x][2]) + t;
            if (p.z() <= 0) continue;
            const float u = f.camera.fx * p.x() / p.z() + f.camera.cx;
            const float v = f.camera.fy * p.y() / p.z() + f.camera.cy;
            const int iu = NearestPixel(u);
            const int iv = NearestPixel(v);
            if (iu < 0 || iv < 0 || iu >= view.index.cols || iv >= view.index.rows) continue;
            if (view.index(iv, iu) < 0) continue;
            ++acc.associated;
            const cv::Vec3f& mv = view.vertices(iv, iu);
            const cv::Vec3f& mn = view.normals(iv, iu);
            const Eigen::Vector3f q(mv[0], mv[1], mv[2]);
            const Eigen::Vector3f m(mn[0], mn[1], mn[2]);
            const Eigen::Vector3f n = R * Eigen::Vector3f(nv[0], nv[1], nv[2]);
            if ((p - q).squaredNorm() > max_d2 || n.dot(m) < cos_max) continue;
            ++acc.inliers;
            const double r = m.dot(p - q);
            Vector6 J;
            J.head<3>() = m.cast<double>();
            J.tail<3>() = p.cross(m).cast<double>();
            acc.A.noalias() += wg2 * J * J.transpose();
            acc.b.noalias() += wg2 * J * r;
            acc.geometric_sq += r * r;
            const Eigen::Vector3d pd = p.cast<double>();
            acc.point_sum += pd;
            acc.point_sq_sum += pd.squaredNorm();
            Eigen::Vector2f g;
            if (o.use_photometric && IntensityGradient(view, iu, iv, g)) {
                // d(I_model(pi(p')))/dp' = grad * dpi/dp'.
                const float iz = 1.0f / p.z();
                const Eigen::Vector3f gp(
                    g.x() * f.camera.fx * iz, g.y() * f.camera.fy * iz,
                    -(g.x() * f.camera.fx * p.x() + g.y() * f.camera.fy * p.y()) * iz * iz);
                const double rp = view.intensity(iv, iu) - f.intensity(y, x) - brightness_offset;
                acc.photometric_sum += rp + brightness_offset;
                ++acc.photometric_pairs;
                Vector6 Jp;
                Jp.head<3>() = gp.cast<double>();
                Jp.tail<3>() = p.cross(gp).cast<double>();
                acc.A.noalias() += Jp * Jp.transpose();
                acc.b.noalias() += Jp * rp;
            }
        }
    }
    return acc;
}

// The finest level's sampling stride (every k-th pixel and row), as Accumulate is called there.
int FineStride(const IcpOptions& o) { return std::max(1, o.fine_stride_px); }

// The model's drawn pixels on the grid of every stride-th pixel and row, as the frame's points
// are sampled.
int DrawnSamples(const ModelView& view, int stride) {
    int drawn = 0;
    for (int y = 0; y < view.index.rows; y += stride) {
        const int* row = view.index[y];
        for (int x = 0; x < view.index.cols; x += stride) drawn += row[x] >= 0 ? 1 : 0;
    }
    return drawn;
}

// The result of the alignment inc (frame camera -> predicted camera) whose finest-level pass
// accumulated acc against a view with drawn_samples model pixels on its grid: Co-Fusion's
// error, the RMS, the coverage and the pass test (the prediction when it fails).
IcpResult Result(const Accumulated& acc, int drawn_samples, bool finite,
                 const Eigen::Isometry3f& inc, const Eigen::Isometry3f& predicted,
                 const IcpOptions& o) {
    IcpResult result;
    const int n = acc.inliers;
    result.inliers = n;
    result.inlier_ratio = acc.associated > 0 ? static_cast<float>(n) / acc.associated : 0.0f;
    result.model_coverage = drawn_samples > 0 ? static_cast<float>(n) / drawn_samples : 0.0f;
    result.icp_error = n > 0 ? std::sqrt(acc.geometric_sq) / n : INFINITY;
    result.rms_m = n > 0 ? std::sqrt(acc.geometric_sq / n) : INFINITY;
    result.camera_from_object = inc.inverse() * predicted;
    result.aligned = result.camera_from_object;
    result.passed = finite && n >= o.min_inliers && result.inlier_ratio >= o.min_inlier_ratio &&
                    result.icp_error < o.error_threshold &&
                    result.model_coverage >= o.min_model_coverage;
    if (!result.passed) result.camera_from_object = predicted;
    return result;
}

}  // namespace

IcpResult AlignProjectiveIcp(const FramePyramid& frame, const SurfelModel& model,
                             const Eigen::Isometry3f& predicted, const IcpOptions& o,
                             const Eigen::Isometry3f* weak_prior) {
    IcpResult result;
    result.camera_from_object = result.aligned = predicted;
    if (frame.levels.empty() || model.Empty()) return result;
    const RenderOptions render{o.min_confidence, o.max_splat_px};

    // inc maps the frame's camera to the predicted camera: p' = inc * p lands on the model as
    // rendered at the predicted pose, so the new pose is inc^-1 * predicted.
    Eigen::Isometry3f inc = Eigen::Isometry3f::Identity();
    // inc where the pose is the weak prior (the pose is inc^-1 * predicted).
    const Eigen::Isometry3f inc_at_prior =
        weak_prior != nullptr ? predicted * weak_prior->inverse() : inc;
    const int levels = static_cast<int>(frame.levels.size());
    const int fine_stride = FineStride(o);
    bool finite = true;
    Accumulated last;  // the finest level's last pass (a coarser one's if a solve diverged)
    int last_level = levels;
    // The frame's brightness offset from the model's colours (the mean photometric residual of
    // the previous iteration): a global illumination change is not a motion.
    double brightness_offset = 0;
    // The model at the predicted pose, drawn once at full resolution, pooled for coarser levels.
    std::vector<ModelView> views(static_cast<size_t>(levels));
    views[0] = RenderModel(model, predicted, frame.levels[0].camera,
                           frame.levels[0].vertices.size(), render);
    for (int level = 1; level < levels; ++level) views[level] = HalveView(views[level - 1]);
    for (int level = levels - 1; level >= 0; --level) {
        const FrameLevel& f = frame.levels[level];
        const ModelView& view = views[static_cast<size_t>(level)];
        const int stride = level == 0 ? fine_stride : 1;
        const int iterations = o.iterations[std::min(level, 2)];
        Accumulated previous;
        Eigen::Isometry3f before_step = inc;
        for (int it = 0; it < iterations; ++it) {
            const Accumulated acc = Accumulate(f, view, inc, stride, o, brightness_offset);
            if (it > 0 && acc.inliers < o.min_inliers_kept * previous.inliers) {
                // The last step threw most inliers away (a diverging step, e.g. the photometric
                // term on a small, finely textured target at a coarse level): undo it, and let
                // the next level go on from the pose before it.
                inc = before_step;
                break;
            }
            last = previous = acc;
            last_level = level;
            if (acc.photometric_pairs > 0)
                brightness_offset = acc.photometric_sum / acc.photometric_pairs;
            if (acc.inliers < 6) break;
            // The twist from inc to inc_at_prior, applied on the left as the steps are.
            Vector6 to_prior = Vector6::Zero();
            if (weak_prior != nullptr) to_prior = Log(inc_at_prior * inc.inverse());
            const Vector6 xi = ConstrainedStep(acc, o.degenerate_eigenvalue_ratio,
                                               weak_prior != nullptr ? &to_prior : nullptr);
            if (!xi.allFinite()) {
                finite = false;
                break;
            }
            before_step = inc;
            inc = Exp(xi) * inc;
            // Converged: later iterations would not move the pose (nor change the error).
            if (xi.head<3>().norm() < o.convergence_m && xi.tail<3>().norm() < o.convergence_rad)
                break;
        }
        if (!finite) break;
    }
    // The coverage compares like with like only at the finest level (its grid, its view).
    return Result(last, last_level == 0 ? DrawnSamples(views[0], fine_stride) : 0, finite, inc,
                  predicted, o);
}

IcpResult ScoreAlignment(const FramePyramid& frame, const SurfelModel& model,
                         const Eigen::Isometry3f& predicted, const Eigen::Isometry3f& inc,
                         bool finite, const IcpOptions& o) {
    if (frame.levels.empty() || model.Empty()) {
        IcpResult none;
        none.camera_from_object = none.aligned = predicted;
        return none;
    }
    const FrameLevel& f = frame.levels[0];
    const ModelView view = RenderModel(model, predicted, f.camera, f.vertices.size(),
                                       RenderOptions{o.min_confidence, o.max_splat_px});
    const int stride = FineStride(o);
    const Accumulated acc = Accumulate(f, view, inc, stride, o, 0.0);
    return Result(acc, DrawnSamples(view, stride), finite && inc.matrix().allFinite(), inc,
                  predicted, o);
}

}  // namespace rgbdbench::preimage
