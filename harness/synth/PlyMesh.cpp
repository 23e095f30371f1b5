#include "harness/synth/PlyMesh.h"

#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "harness/common/Error.h"

namespace rgbdbench::synth {

namespace {

struct Property {
    std::string name;
    std::string type;             // scalar type, or the item type of a list
    std::string list_count_type;  // non-empty for list properties
};

struct Element {
    std::string name;
    long long count = 0;
    std::vector<Property> properties;
};

int TypeSize(const std::string& type, const std::string& where) {
    static const std::map<std::string, int> sizes = {
        {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
        {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
        {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
    const auto it = sizes.find(type);
    if (it == sizes.end()) throw harness::Error(where + ": unknown PLY type '" + type + "'");
    return it->second;
}

double ReadBinary(std::istream& in, const std::string& type, const std::string& where) {
    unsigned char bytes[8];
    const int size = TypeSize(type, where);
    if (!in.read(reinterpret_cast<char*>(bytes), size))
        throw harness::Error(where + ": file ends inside the data");
    // Little-endian host assumed (x86, ARM): memcpy into the native type.
    auto as = [&](auto value) {
        std::memcpy(&value, bytes, sizeof value);
        return static_cast<double>(value);
    };
    if (type == "char" || type == "int8") return as(int8_t{});
    if (type == "uchar" || type == "uint8") return as(uint8_t{});
    if (type == "short" || type == "int16") return as(int16_t{});
    if (type == "ushort" || type == "uint16") return as(uint16_t{});
    if (type == "int" || type == "int32") return as(int32_t{});
    if (type == "uint" || type == "uint32") return as(uint32_t{});
    if (type == "float" || type == "float32") return as(float{});
    return as(double{});
}

}  // namespace

Mesh ReadPlyMesh(const std::filesystem::path& file) {
    const std::string where = file.string();
    std::ifstream in(file, std::ios::binary);
    if (!in) throw harness::Error(where + ": cannot open");
    std::string line;
    int line_number = 0;
    auto next_line = [&]() -> std::string& {
        if (!std::getline(in, line)) throw harness::Error(where + ": header ends early");
        ++line_number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        return line;
    };
    if (next_line() != "ply") throw harness::Error(where + ":1: not a PLY file (no 'ply' line)");
    bool binary = false;
    std::vector<Element> elements;
    while (next_line() != "end_header") {
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        const std::string at = where + ":" + std::to_string(line_number);
        if (keyword == "format") {
            std::string format;
            words >> format;
            if (format == "binary_little_endian") binary = true;
            else if (format != "ascii")
                throw harness::Error(at + ": PLY format '" + format +
                                     "' not supported (ascii, binary_little_endian)");
        } else if (keyword == "element") {
            Element e;
            if (!(words >> e.name >> e.count) || e.count < 0)
                throw harness::Error(at + ": bad element line");
            elements.push_back(e);
        } else if (keyword == "property") {
            if (elements.empty()) throw harness::Error(at + ": property before any element");
            Property p;
            std::string type;
            words >> type;
            if (type == "list") {
                words >> p.list_count_type >> p.type >> p.name;
                TypeSize(p.list_count_type, at);
            } else {
                p.type = type;
                words >> p.name;
            }
            TypeSize(p.type, at);
            elements.back().properties.push_back(p);
        } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
            throw harness::Error(at + ": unknown header line '" + line + "'");
        }
    }

    Mesh mesh;
    mesh.materials = {Material{}};
    bool has_normals = false, has_colors = false;
    std::istringstream* ascii_line = nullptr;
    std::istringstream words;
    auto read_value = [&](const std::string& type) -> double {
        if (binary) return ReadBinary(in, type, where);
        double v;
        if (!(*ascii_line >> v))
            throw harness::Error(where + ":" + std::to_string(line_number) + ": expected a number");
        return v;
    };
    for (const Element& e : elements) {
        for (long long i = 0; i < e.count; ++i) {
            if (!binary) {
                next_line();
                words = std::istringstream(line);
                ascii_line = &words;
            }
            std::map<std::string, double> scalars;
            std::vector<int> indices;
            for (const Property& p : e.properties) {
                if (!p.list_count_type.empty()) {
                    const int n = static_cast<int>(read_value(p.list_count_type));
                    for (int k = 0; k < n; ++k)
                        indices.push_back(static_cast<int>(read_value(p.type)));
                } else {
                    scalars[p.name] = read_value(p.type);
                }
            }
            if (e.name == "vertex") {
                if (!scalars.count("x") || !scalars.count("y") || !scalars.count("z"))
                    throw harness::Error(where + ": vertices need x, y, z");
                Eigen::Vector3f n = Eigen::Vector3f::UnitZ(), c(0.7f, 0.7f, 0.7f);
                if (scalars.count("nx") && scalars.count("ny") && scalars.count("nz")) {
                    has_normals = true;
                    n = Eigen::Vector3f(scalars["nx"], scalars["ny"], scalars["nz"]);
                    if (n.norm() == 0) n = Eigen::Vector3f::UnitZ();
                }
                if (scalars.count("red") && scalars.count("green") && scalars.count("blue")) {
                    has_colors = true;
                    c = Eigen::Vector3f(scalars["red"], scalars["green"], scalars["blue"]) / 255.0f;
                }
                mesh.AddVertex(Eigen::Vector3f(scalars["x"], scalars["y"], scalars["z"]), n,
                               Eigen::Vector2f::Zero(), c);
            } else if (e.name == "face") {
                if (indices.size() < 3)
                    throw harness::Error(where + ": face " + std::to_string(i) +
                                         " has fewer than 3 vertices");
                for (size_t k = 1; k + 1 < indices.size(); ++k)
                    mesh.triangles.push_back({{indices[0], indices[k], indices[k + 1]}, 0});
            }
        }
    }
    (void)has_colors;
    // Indices are checked before the normals are computed from them: a face naming a vertex
    // that does not exist must be an error, not a read past the vertex array.
    CheckMesh(mesh, where);
    if (!has_normals) ComputeVertexNormals(mesh);
    return mesh;
}

}  // namespace rgbdbench::synth
