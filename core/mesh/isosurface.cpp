#include "mesh/isosurface.h"

#include "mesh/internal/field_implicit_function.h"
#include "mesh/internal/vtk_conversion.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSampleFunction.h>

#include <chrono>
#include <cmath>
#include <utility>

namespace mv {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void fillNormals(const Field& field, TriangleMesh& mesh)
{
    const size_t n = mesh.pointCount();
    mesh.normals.assign(3 * n, 0.0f);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t i = range.begin(); i != range.end(); ++i) {
            const float* p = &mesh.points[3 * i];
            const Vec3 g = field.sample(Vec3(p[0], p[1], p[2])).gradient;
            const double len = g.norm();
            // grad F vanishes only where the surface is not smooth; any unit vector is as good as none there.
            const Vec3 nrm = len > 0 ? Vec3(-g / len) : Vec3(0, 0, 1);
            for (int a = 0; a < 3; ++a)
                mesh.normals[3 * i + a] = float(nrm[a]);
        }
    });
}

} // namespace

Isosurface extractIsosurface(const Field& field, const IsosurfaceOptions& options)
{
    Isosurface out;
    out.grid = sampleGrid(field.bounds(), options.grid);
    const SampleGrid& g = out.grid;
    const Box box = g.box();

    auto start = std::chrono::steady_clock::now();
    vtkNew<FieldImplicitFunction> function;
    function->setField(&field);
    vtkNew<vtkSampleFunction> sample;
    sample->SetImplicitFunction(function);
    sample->SetModelBounds(box.lo.x(), box.hi.x(), box.lo.y(), box.hi.y(), box.lo.z(), box.hi.z());
    sample->SetSampleDimensions(g.cells[0] + 1, g.cells[1] + 1, g.cells[2] + 1);
    sample->SetOutputScalarTypeToDouble();
    sample->ComputeNormalsOff();
    sample->CappingOff();
    sample->Update();
    out.evaluations = g.samples();
    out.sampleSeconds = secondsSince(start);

    start = std::chrono::steady_clock::now();
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputConnection(sample->GetOutputPort());
    contour->SetNumberOfContours(1);
    contour->SetValue(0, 0.0);
    contour->ComputeNormalsOff();
    contour->ComputeGradientsOff();
    contour->ComputeScalarsOff();
    contour->InterpolateAttributesOff();
    contour->Update();
    out.mesh = toTriangleMesh(contour->GetOutput());
    // Flying Edges orients its triangles towards increasing scalars, here increasing -F: into the liquid.
    for (size_t t = 0; t < out.mesh.triangleCount(); ++t)
        std::swap(out.mesh.triangles[3 * t + 1], out.mesh.triangles[3 * t + 2]);
    out.contourSeconds = secondsSince(start);

    if (options.normals) {
        start = std::chrono::steady_clock::now();
        fillNormals(field, out.mesh);
        out.evaluations += out.mesh.pointCount();
        out.normalSeconds = secondsSince(start);
    }
    return out;
}

} // namespace mv
