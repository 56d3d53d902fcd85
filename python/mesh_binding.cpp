// Scene.mesh and Scene.mesh_volume: the isosurface of a frame and CGAL's measure of it, as metavol mesh.
// Present only in a build with the mesh module (VTK and CGAL).
#include "arrays.h"
#include "bindings.h"
#include "long_call.h"

#ifdef METAVOL_WITH_MESH
#include "field/kernel.h"
#include "mesh/cgal_mesh_check.h"
#include "mesh/extraction_cost.h"
#include "mesh/isosurface.h"

#include <pybind11/stl.h>
#endif

namespace py = pybind11;

namespace mv::python {

#ifdef METAVOL_WITH_MESH
namespace {

struct MeshRequest {
    int frame = 0;
    int resolution = 128;
    double cellEdge = 0;
    bool narrowBand = false;
    double memoryBudgetMb = double(kDefaultMeshMemoryBudget) / 1e6;
};

// The grid checks of metavol mesh, then the extraction with the GIL released.
Isosurface surfaceOf(const Scene& scene, const MeshRequest& r, const CallControl& control)
{
    checkFrame(scene, r.frame);
    if (r.cellEdge <= 0 && (r.resolution < 4 || r.resolution > 4096))
        throw py::value_error("resolution: must be between 4 and 4096, got " + std::to_string(r.resolution));
    const Field field(scene.ballsAtFrame(r.frame), kernelByName(scene.kernel), scene.threshold);
    IsosurfaceOptions iso;
    iso.grid.resolution = r.resolution;
    iso.grid.cellEdge = r.cellEdge;
    iso.grid.memoryBudget = uint64_t(r.memoryBudgetMb * 1e6);
    iso.narrowBand = r.narrowBand;
    const SampleGrid grid = sampleGrid(field.bounds(), iso.grid);
    checkFloatRange(grid, "scene");
    WorkMeter meter = callMeter(control);
    const double terms = predictExtractionTerms(field, grid);
    meter.refuseIfPredictedOver(terms, "the extraction");
    meter.setExpected(terms);
    Isosurface surface;
    runLongCall(meter, control, [&] {
        surface = extractIsosurface(field, iso);
        meter.add(uint64_t(terms));
        meter.throwIfStopped();
    });
    return surface;
}

py::tuple meshArrays(TriangleMesh&& mesh)
{
    std::vector<double> points(mesh.points.begin(), mesh.points.end());
    std::vector<int64_t> faces(mesh.triangles.begin(), mesh.triangles.end());
    const auto v = py::ssize_t(mesh.pointCount()), f = py::ssize_t(mesh.triangleCount());
    return py::make_tuple(arrayOf(std::move(points), {v, 3}), arrayOf(std::move(faces), {f, 3}));
}

template <typename Fn>
void defMeshCall(py::class_<Scene>& scene, const char* name, Fn&& fn, const char* doc)
{
    scene.def(
        name,
        [fn](const Scene& s, int resolution, int frame, double cellEdge, bool narrowBand, double memoryBudgetMb,
             double termBudget, int threads, py::object progress) {
            const MeshRequest r{frame, resolution, cellEdge, narrowBand, memoryBudgetMb};
            return fn(surfaceOf(s, r, CallControl{std::move(progress), threads, termBudget}));
        },
        py::arg("resolution") = 128, py::arg("frame") = 0, py::arg("cell_edge") = 0.0, py::arg("narrow_band") = false,
        py::arg("memory_budget") = double(kDefaultMeshMemoryBudget) / 1e6,
        py::arg("term_budget") = double(kDefaultTermBudget), py::arg("threads") = 0, py::arg("progress") = py::none(),
        doc);
}

} // namespace
#endif

void bindMesh(py::module_& m)
{
#ifdef METAVOL_WITH_MESH
    m.attr("has_mesh") = true;
    auto scene = py::reinterpret_borrow<py::class_<Scene>>(m.attr("Scene"));
    defMeshCall(
        scene, "mesh", [](Isosurface s) { return meshArrays(std::move(s.mesh)); },
        "The isosurface {F = 0} of a frame as (verts (V, 3) float64, faces (F, 3) int64), faces counter-clockwise "
        "seen from outside; as metavol mesh --resolution (VTK's Flying Edges on a padded grid).");
    defMeshCall(
        scene, "mesh_volume",
        [](const Isosurface& s) -> py::object {
            const CgalMeshCheck check = cgalMeshCheck(s.mesh);
            return check.volume ? py::object(py::float_(*check.volume)) : py::object(py::none());
        },
        "The volume CGAL measures of the mesh that mesh() returns (volume_cgal of metavol mesh --json); None when "
        "the mesh is not closed.");
#else
    m.attr("has_mesh") = false;
#endif
}

} // namespace mv::python
