// All of the project's CGAL is in this file: its templates are heavy to compile.
#include "mesh/cgal_mesh_check.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

namespace mv {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

} // namespace

CgalMeshCheck cgalMeshCheck(const TriangleMesh& mesh)
{
    CgalMeshCheck check;
    SurfaceMesh sm;
    const size_t n = mesh.pointCount();
    sm.reserve(SurfaceMesh::size_type(n), SurfaceMesh::size_type(3 * mesh.triangleCount() / 2),
               SurfaceMesh::size_type(mesh.triangleCount()));
    for (size_t i = 0; i < n; ++i)
        sm.add_vertex(Kernel::Point_3(mesh.points[3 * i], mesh.points[3 * i + 1], mesh.points[3 * i + 2]));

    // Surface_mesh numbers faces in the order they are added; acceptedFace maps them back to triangles.
    std::vector<uint32_t> acceptedFace;
    acceptedFace.reserve(mesh.triangleCount());
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const uint32_t* c = &mesh.triangles[3 * t];
        SurfaceMesh::Face_index f = SurfaceMesh::null_face();
        if (c[0] != c[1] && c[1] != c[2] && c[0] != c[2])
            f = sm.add_face(SurfaceMesh::Vertex_index(c[0]), SurfaceMesh::Vertex_index(c[1]),
                            SurfaceMesh::Vertex_index(c[2]));
        if (f == SurfaceMesh::null_face())
            ++check.rejectedTriangles;
        else
            acceptedFace.push_back(uint32_t(t));
    }

    for (auto h : sm.halfedges())
        if (sm.is_border(h))
            ++check.borderEdges;
    check.closed = check.rejectedTriangles == 0 && CGAL::is_closed(sm);

    auto componentMap = sm.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:component", 0).first;
    check.components = sm.number_of_faces() > 0 ? PMP::connected_components(sm, componentMap) : 0;
    check.triangleComponent.assign(mesh.triangleCount(), CgalMeshCheck::kRejected);
    for (auto f : sm.faces())
        check.triangleComponent[acceptedFace[size_t(f)]] = uint32_t(componentMap[f]);

    if (check.closed)
        check.volume = sm.number_of_faces() > 0 ? PMP::volume(sm) : 0.0;
    return check;
}

} // namespace mv
