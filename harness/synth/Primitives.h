// Tessellated rigid primitives, centred on their object origin: boxes (a "book" is a thin box
// with a material per face), cylinders ("cup"), spheres and flat rectangles (walls, floor).
#pragma once

#include <array>

#include "harness/synth/Mesh.h"

namespace rgbdbench::synth {

// Faces in this order: +x, -x, +y, -y, +z, -z; face k uses materials[k]. Each face is split into
// subdivisions x subdivisions quads (finer tessellation keeps near-plane clipping local).
Mesh MakeBox(const Eigen::Vector3f& size_m, const std::array<Material, 6>& materials,
             int subdivisions = 1);

// Axis along y (height_m), side uses material 0 (u around from -z towards +x, so u = 0 faces
// -z; v down), both caps material 1.
Mesh MakeCylinder(float radius_m, float height_m, const Material& side, const Material& caps,
                  int segments = 48);

// Latitude-longitude sphere, one material.
Mesh MakeSphere(float radius_m, const Material& material, int segments = 32);

// A rectangle in the object's x-y plane (z = 0), normal -z, size_m.x() by size_m.y(), tiled
// into cells x cells quads; uv spans [0, repeats] in both directions.
Mesh MakeRectangle(const Eigen::Vector2f& size_m, const Material& material, int cells = 8,
                   float repeats = 1.0f);

}  // namespace rgbdbench::synth
