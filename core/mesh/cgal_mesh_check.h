#pragma once
#include "mesh/triangle_mesh.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace mv {

// What CGAL says about a mesh: an independent look from another library at what VTK produced.
struct CgalMeshCheck {
    bool closed = false;                     // every triangle accepted and no border edge (CGAL::is_closed)
    size_t rejectedTriangles = 0;            // triangles Surface_mesh refused: a non-manifold edge or a repeated corner
    size_t borderEdges = 0;                  // edges with a triangle on one side only
    size_t components = 0;                   // connected components of the accepted triangles
    std::vector<uint32_t> triangleComponent; // per triangle; kRejected for a refused one
    std::optional<double> volume;            // PMP::volume (signed: > 0 for outward triangles); only when closed

    static constexpr uint32_t kRejected = std::numeric_limits<uint32_t>::max();
};

// Builds a CGAL::Surface_mesh from the mesh and checks it. A mesh that is not closed is reported, never
// measured: volume stays empty. Single-threaded and deterministic.
CgalMeshCheck cgalMeshCheck(const TriangleMesh& mesh);

} // namespace mv
