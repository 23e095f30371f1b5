#include "PlyExport.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace rgbdbench::preimage {

void WriteSurfelPly(const std::string& path, const SurfelModel& model) {
    const std::filesystem::path p(path);
    std::error_code ec;
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
    std::ofstream out(p);
    if (!out) throw std::runtime_error("cannot write the surfel model to " + path);
    out << "ply\nformat ascii 1.0\ncomment rgbdbench OTR pre-image, object coordinates (m)\n"
        << "element vertex " << model.surfels.size() << "\n"
        << "property float x\nproperty float y\nproperty float z\n"
        << "property float nx\nproperty float ny\nproperty float nz\n"
        << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        << "property float radius\nproperty float confidence\nend_header\n";
    auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 255.0f))); };
    for (const Surfel& s : model.surfels)
        out << s.position.x() << ' ' << s.position.y() << ' ' << s.position.z() << ' '
            << s.normal.x() << ' ' << s.normal.y() << ' ' << s.normal.z() << ' '
            << byte(s.color.x()) << ' ' << byte(s.color.y()) << ' ' << byte(s.color.z()) << ' '
            << s.radius_m << ' ' << s.confidence << '\n';
    out.flush();
    if (!out) throw std::runtime_error("writing the surfel model to " + path + " failed");
}

}  // namespace rgbdbench::preimage
