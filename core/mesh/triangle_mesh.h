#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mv {

// A triangle mesh as it crosses from the mesh module to core, app and ui: no VTK or CGAL types.
struct TriangleMesh {
    std::vector<float> points;       // #points * 3 coordinates, x y z (scene units)
    std::vector<uint32_t> triangles; // #triangles * 3 point indices, counter-clockwise seen from outside
    std::vector<float> normals;      // empty, or #points * 3: the unit outward normal -grad F / |grad F|

    size_t pointCount() const { return points.size() / 3; }
    size_t triangleCount() const { return triangles.size() / 3; }
    bool hasNormals() const { return !normals.empty(); }
    // Sizes match and every index is in range.
    bool isValid() const;
};

} // namespace mv
