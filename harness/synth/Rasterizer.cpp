#include "harness/synth/Rasterizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harness/common/Error.h"

namespace rgbdbench::synth {

namespace {

// A vertex in camera coordinates with the attributes interpolated across a triangle.
struct ClipVertex {
    Eigen::Vector3f p;  // camera frame
    Eigen::Vector3f n;  // camera frame
    Eigen::Vector2f uv;
    Eigen::Vector3f color;
};

ClipVertex Lerp(const ClipVertex& a, const ClipVertex& b, float t) {
    return {a.p + t * (b.p - a.p), a.n + t * (b.n - a.n), a.uv + t * (b.uv - a.uv),
            a.color + t * (b.color - a.color)};
}

// Sutherland-Hodgman against z >= near: a triangle becomes 0, 3 or 4 vertices.
int ClipNear(const ClipVertex in[3], ClipVertex out[4]) {
    const float near = static_cast<float>(kNearPlaneM);
    int count = 0;
    for (int i = 0; i < 3; ++i) {
        const ClipVertex& a = in[i];
        const ClipVertex& b = in[(i + 1) % 3];
        const bool a_in = a.p.z() >= near, b_in = b.p.z() >= near;
        if (a_in) out[count++] = a;
        if (a_in != b_in) out[count++] = Lerp(a, b, (near - a.p.z()) / (b.p.z() - a.p.z()));
    }
    return count;
}

Eigen::Vector3f SampleBilinear(const cv::Mat& texture, const Eigen::Vector2f& uv) {
    const float x = uv.x() * texture.cols - 0.5f, y = uv.y() * texture.rows - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float ax = x - fx, ay = y - fy;
    auto wrap = [](int v, int n) { return ((v % n) + n) % n; };
    const int x0 = wrap(static_cast<int>(fx), texture.cols), x1 = wrap(x0 + 1, texture.cols);
    const int y0 = wrap(static_cast<int>(fy), texture.rows), y1 = wrap(y0 + 1, texture.rows);
    auto at = [&](int yy, int xx) {
        const cv::Vec3b& c = texture.at<cv::Vec3b>(yy, xx);
        return Eigen::Vector3f(c[0], c[1], c[2]);
    };
    const Eigen::Vector3f top = (1 - ax) * at(y0, x0) + ax * at(y0, x1);
    const Eigen::Vector3f bottom = (1 - ax) * at(y1, x0) + ax * at(y1, x1);
    return ((1 - ay) * top + ay * bottom) / 255.0f;
}

struct Projector {
    float fx, fy, cx, cy;
    Eigen::Vector2f operator()(const Eigen::Vector3f& p) const {
        return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
    }
};

// Calls shade(x, y, z, b0/z0, b1/z1, b2/z2 normalised weights) for every pixel centre inside the
// projected triangle (edges inclusive) within [0, width) x [0, height).
template <class Shade>
void RasterizeTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                       const Projector& project, int width, int height, Shade&& shade) {
    const Eigen::Vector2f pa = project(a.p), pb = project(b.p), pc = project(c.p);
    const float area =
        (pb.x() - pa.x()) * (pc.y() - pa.y()) - (pb.y() - pa.y()) * (pc.x() - pa.x());
    if (std::abs(area) < 1e-9f) return;
    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({pa.x(), pb.x(), pc.x()}))));
    const int x1 =
        std::min(width - 1, static_cast<int>(std::floor(std::max({pa.x(), pb.x(), pc.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({pa.y(), pb.y(), pc.y()}))));
    const int y1 =
        std::min(height - 1, static_cast<int>(std::floor(std::max({pa.y(), pb.y(), pc.y()}))));
    if (x0 > x1 || y0 > y1) return;
    const float inv_area = 1.0f / area;
    const float iza = 1.0f / a.p.z(), izb = 1.0f / b.p.z(), izc = 1.0f / c.p.z();
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const float px = static_cast<float>(x), py = static_cast<float>(y);
            const float w0 =
                ((pb.x() - px) * (pc.y() - py) - (pb.y() - py) * (pc.x() - px)) * inv_area;
            const float w1 =
                ((pc.x() - px) * (pa.y() - py) - (pc.y() - py) * (pa.x() - px)) * inv_area;
            const float w2 = 1.0f - w0 - w1;
            if (w0 < 0 || w1 < 0 || w2 < 0) continue;
            const float iz = w0 * iza + w1 * izb + w2 * izc;
            const float z = 1.0f / iz;
            shade(x, y, z, w0 * iza * z, w1 * izb * z, w2 * izc * z);
        }
    }
}

// Transforms, clips and rasterises every triangle of mesh; shade gets the clipped triangle and
// its serial number (one per clipped triangle) too.
template <class Shade>
void RasterizeMesh(const Mesh& mesh, const Eigen::Isometry3f& camera_from_object,
                   const Projector& project, int width, int height, Shade&& shade) {
    const Eigen::Matrix3f rotation = camera_from_object.rotation();
    std::vector<ClipVertex> vertices(mesh.positions.size());
    int serial = 0;
    for (size_t i = 0; i < vertices.size(); ++i)
        vertices[i] = {camera_from_object * mesh.positions[i], rotation * mesh.normals[i],
                       mesh.uvs[i], mesh.colors[i]};
    for (const Triangle& t : mesh.triangles) {
        const ClipVertex in[3] = {vertices[t.vertices[0]], vertices[t.vertices[1]],
                                  vertices[t.vertices[2]]};
        ClipVertex clipped[4];
        const int n = ClipNear(in, clipped);
        for (int k = 1; k + 1 < n; ++k, ++serial)
            RasterizeTriangle(clipped[0], clipped[k], clipped[k + 1], project, width, height,
                              [&](int x, int y, float z, float b0, float b1, float b2) {
                                  shade(t, clipped[0], clipped[k], clipped[k + 1], serial, x, y, z,
                                        b0, b1, b2);
                              });
    }
}

void CheckCamera(const PinholeCamera& camera) {
    if (camera.width_px <= 0 || camera.height_px <= 0 || !(camera.fx > 0) || !(camera.fy > 0))
        throw harness::Error("synth: camera needs a positive image size and focal length");
}

}  // namespace

RenderedFrame RenderScene(const FrameScene& scene) {
    const PinholeCamera& camera = scene.camera;
    CheckCamera(camera);
    const int w = camera.width_px, h = camera.height_px;
    RenderedFrame frame;
    frame.rgb = cv::Mat(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
    frame.depth_m = cv::Mat(h, w, CV_32FC1, cv::Scalar(0));
    frame.object_id = cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
    const Projector project{static_cast<float>(camera.fx), static_cast<float>(camera.fy),
                            static_cast<float>(camera.cx), static_cast<float>(camera.cy)};

    // Pass 1, visibility: the nearest fragment's clipped triangle and perspective-correct
    // barycentric weights per pixel. Pass 2 shades every pixel once.
    struct Fragment {
        ClipVertex a, b, c;
        const Material* material;
        uint8_t id;
    };
    std::vector<Fragment> fragments;
    cv::Mat zbuffer(h, w, CV_32FC1, cv::Scalar(std::numeric_limits<float>::infinity()));
    cv::Mat fragment_of(h, w, CV_32SC1, cv::Scalar(-1));
    cv::Mat weights(h, w, CV_32FC2);
    for (const SceneObject& object : scene.objects) {
        const Mesh& mesh = *object.mesh;
        const Eigen::Isometry3f camera_from_object =
            (camera.camera_from_world * object.world_from_object).cast<float>();
        int last_serial = -1, current = -1;
        RasterizeMesh(
            mesh, camera_from_object, project, w, h,
            [&](const Triangle& t, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                int serial, int x, int y, float z, float b0, float b1, float) {
                float& depth = zbuffer.at<float>(y, x);
                if (z >= depth) return;
                depth = z;
                if (serial != last_serial) {
                    fragments.push_back({a, b, c, &mesh.materials[t.material], object.id});
                    current = static_cast<int>(fragments.size()) - 1;
                    last_serial = serial;
                }
                fragment_of.at<int>(y, x) = current;
                weights.at<cv::Vec2f>(y, x) = cv::Vec2f(b0, b1);
            });
    }

    const Lighting& light = scene.lighting;
    const Eigen::Vector3f to_light =
        (camera.camera_from_world.rotation() * light.direction_to_light.normalized()).cast<float>();
    const Eigen::Vector3f light_color = light.color.cast<float>();
    const float ambient = static_cast<float>(light.ambient),
                diffuse = static_cast<float>(light.diffuse);
    for (int y = 0; y < h; ++y) {
        const int* fragment_row = fragment_of.ptr<int>(y);
        const cv::Vec2f* weight_row = weights.ptr<cv::Vec2f>(y);
        const float* z_row = zbuffer.ptr<float>(y);
        cv::Vec3b* rgb_row = frame.rgb.ptr<cv::Vec3b>(y);
        float* depth_row = frame.depth_m.ptr<float>(y);
        uint8_t* id_row = frame.object_id.ptr<uint8_t>(y);
        for (int x = 0; x < w; ++x) {
            if (fragment_row[x] < 0) continue;
            const Fragment& f = fragments[fragment_row[x]];
            const float b0 = weight_row[x][0], b1 = weight_row[x][1], b2 = 1.0f - b0 - b1;
            const Material& material = *f.material;
            Eigen::Vector3f albedo = material.color;
            if (!material.texture.empty())
                albedo = albedo.cwiseProduct(
                    SampleBilinear(material.texture, b0 * f.a.uv + b1 * f.b.uv + b2 * f.c.uv));
            else albedo = albedo.cwiseProduct(b0 * f.a.color + b1 * f.b.color + b2 * f.c.color);
            Eigen::Vector3f n = b0 * f.a.n + b1 * f.b.n + b2 * f.c.n;
            const Eigen::Vector3f p = b0 * f.a.p + b1 * f.b.p + b2 * f.c.p;
            if (n.dot(p) > 0) n = -n;  // two-sided: the side facing the camera
            const float lambert = std::max(0.0f, n.normalized().dot(to_light));
            const Eigen::Vector3f rgb =
                255.0f * albedo.cwiseProduct(light_color) * (ambient + diffuse * lambert);
            rgb_row[x] =
                cv::Vec3b(cv::saturate_cast<uchar>(rgb.x()), cv::saturate_cast<uchar>(rgb.y()),
                          cv::saturate_cast<uchar>(rgb.z()));
            depth_row[x] = z_row[x];
            id_row[x] = f.id;
        }
    }
    return frame;
}

cv::Mat RenderSilhouette(const Mesh& mesh, const Eigen::Isometry3d& camera_from_object,
                         const PinholeCamera& camera, int margin_px) {
    CheckCamera(camera);
    const int w = camera.width_px + 2 * margin_px, h = camera.height_px + 2 * margin_px;
    cv::Mat mask(h, w, CV_8UC1, cv::Scalar(0));
    const Projector project{static_cast<float>(camera.fx), static_cast<float>(camera.fy),
                            static_cast<float>(camera.cx + margin_px),
                            static_cast<float>(camera.cy + margin_px)};
    RasterizeMesh(mesh, camera_from_object.cast<float>(), project, w, h,
                  [&](const Triangle&, const ClipVertex&, const ClipVertex&, const ClipVertex&, int,
                      int x, int y, float, float, float, float) { mask.at<uint8_t>(y, x) = 255; });
    return mask;
}

}  // namespace rgbdbench::synth
