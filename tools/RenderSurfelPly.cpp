// A picture of an exported pre-image (the ASCII surfel PLY that export_model_path writes):
// the surfels splatted as shaded discs, z-buffered, from three viewpoints turned about the
// model's vertical axis, side by side in one PNG.
//
//   build/tools/render_surfel_ply MODEL.ply OUT.png [YAW_STEP_DEG]
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Point {
    Eigen::Vector3f p, n, c;  // position, normal, colour (0..255)
    float radius = 0;
};

// Reads the PLY our PlyExport writes (ASCII, x y z nx ny nz red green blue radius confidence).
std::vector<Point> ReadSurfelPly(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::string line;
    size_t count = 0;
    std::getline(in, line);
    if (line != "ply") throw std::runtime_error(path + ": not a PLY file");
    while (std::getline(in, line) && line != "end_header") {
        if (line.rfind("format", 0) == 0 && line.find("ascii") == std::string::npos)
            throw std::runtime_error(path + ": only the ASCII PLY of export_model_path is read");
        if (line.rfind("element vertex ", 0) == 0) count = std::stoul(line.substr(15));
    }
    std::vector<Point> points;
    points.reserve(count);
    for (size_t i = 0; i < count && std::getline(in, line); ++i) {
        std::istringstream row(line);
        Point q;
        float confidence = 0;
        row >> q.p.x() >> q.p.y() >> q.p.z() >> q.n.x() >> q.n.y() >> q.n.z() >> q.c.x() >>
            q.c.y() >> q.c.z() >> q.radius >> confidence;
        if (!row) throw std::runtime_error(path + ": bad vertex line " + std::to_string(i + 1));
        points.push_back(q);
    }
    if (points.size() != count) throw std::runtime_error(path + ": fewer vertices than declared");
    return points;
}

// One view: the camera looks at the model's centre from distance, turned by yaw about the
// model's y axis (object coordinates are the first frame's camera axes: y down, z forward).
cv::Mat Render(const std::vector<Point>& points, const Eigen::Vector3f& centre, float extent,
               float yaw_deg, cv::Size size) {
    const float f = 1.2f * size.width;
    const float distance = f * extent / (0.42f * size.width) + extent;  // the model spans ~80%
    const Eigen::Matrix3f R =
        Eigen::AngleAxisf(yaw_deg * static_cast<float>(M_PI) / 180.0f, Eigen::Vector3f::UnitY())
            .toRotationMatrix();
    cv::Mat image(size, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::Mat_<float> zbuf(size, std::numeric_limits<float>::max());
    const Eigen::Vector3f light = Eigen::Vector3f(0.3f, -0.5f, -1.0f).normalized();
    for (const Point& q : points) {
        const Eigen::Vector3f p = R * (q.p - centre) + Eigen::Vector3f(0, 0, distance);
        const Eigen::Vector3f n = R * q.n;
        if (p.z() <= 0 || n.dot(p) >= 0) continue;  // behind or seen from the back
        const float u = f * p.x() / p.z() + size.width / 2.0f;
        const float v = f * p.y() / p.z() + size.height / 2.0f;
        // Grazing surfels have huge radii; capped, they stay points instead of blobs.
        const int r = std::clamp(static_cast<int>(std::ceil(q.radius * f / p.z())), 1, 3);
        const float shade = 0.8f + 0.4f * std::max(0.0f, -n.dot(light));
        const cv::Vec3b bgr(cv::saturate_cast<uint8_t>(q.c.z() * shade),
                            cv::saturate_cast<uint8_t>(q.c.y() * shade),
                            cv::saturate_cast<uint8_t>(q.c.x() * shade));
        for (int y = static_cast<int>(v) - r; y <= static_cast<int>(v) + r; ++y)
            for (int x = static_cast<int>(u) - r; x <= static_cast<int>(u) + r; ++x) {
                if (x < 0 || y < 0 || x >= size.width || y >= size.height) continue;
                if ((x - u) * (x - u) + (y - v) * (y - v) > r * r || zbuf(y, x) <= p.z()) continue;
                zbuf(y, x) = p.z();
                image.at<cv::Vec3b>(y, x) = bgr;
            }
    }
    cv::putText(image, "yaw " + std::to_string(static_cast<int>(yaw_deg)) + " deg", {8, 22},
                cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
    return image;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3 || argc > 4) {
        std::cerr << "usage: " << argv[0] << " MODEL.ply OUT.png [YAW_STEP_DEG]\n";
        return 2;
    }
    try {
        const std::vector<Point> points = ReadSurfelPly(argv[1]);
        if (points.empty()) throw std::runtime_error(std::string(argv[1]) + ": no surfels");
        const float step = argc == 4 ? std::stof(argv[3]) : 45.0f;
        // Robust centre and extent: the median position, the 95th percentile distance from it.
        std::vector<float> xs, ys, zs;
        for (const Point& q : points)
            xs.push_back(q.p.x()), ys.push_back(q.p.y()), zs.push_back(q.p.z());
        auto median = [](std::vector<float> v) {
            std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
            return v[v.size() / 2];
        };
        const Eigen::Vector3f centre(median(xs), median(ys), median(zs));
        std::vector<float> d;
        for (const Point& q : points) d.push_back((q.p - centre).norm());
        std::nth_element(d.begin(), d.begin() + d.size() * 95 / 100, d.end());
        const float extent = std::max(1e-3f, d[d.size() * 95 / 100]);
        std::vector<cv::Mat> views;
        for (float yaw : {-step, 0.0f, step})
            views.push_back(Render(points, centre, extent, yaw, {400, 400}));
        cv::Mat out;
        cv::hconcat(views, out);
        cv::putText(out, std::to_string(points.size()) + " surfels", {out.cols - 150, 22},
                    cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
        if (!cv::imwrite(argv[2], out))
            throw std::runtime_error(std::string("cannot write ") + argv[2]);
    } catch (const std::exception& e) {
        std::cerr << "render_surfel_ply: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
