#include "mesh/triangle_mesh.h"

#include <algorithm>

namespace mv {

bool TriangleMesh::isValid() const
{
    if (points.size() % 3 != 0 || triangles.size() % 3 != 0)
        return false;
    if (!normals.empty() && normals.size() != points.size())
        return false;
    const size_t n = pointCount();
    return std::all_of(triangles.begin(), triangles.end(), [n](uint32_t i) { return i < n; });
}

} // namespace mv
