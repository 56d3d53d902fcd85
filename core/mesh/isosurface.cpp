#include "mesh/isosurface.h"

#include "mesh/internal/field_implicit_function.h"
#include "mesh/internal/vtk_conversion.h"
#include "volume/inclusion.h"
#include "wall_clock.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSampleFunction.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <utility>

namespace mv {

namespace {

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

// -F on the grid, evaluated only where a block of cells is undetermined by the tight inclusion; certified blocks
// get -1 (inside) or +1 (outside) at the samples no undetermined block shares.
vtkSmartPointer<vtkImageData> sampleNarrowBand(const Field& field, const SampleGrid& g, uint64_t& evaluations)
{
    const Box box = g.box();
    const int nx = g.cells[0] + 1, ny = g.cells[1] + 1, nz = g.cells[2] + 1;
    double spacing[3];
    for (int a = 0; a < 3; ++a)
        spacing[a] = (box.hi[a] - box.lo[a]) / g.cells[a];
    const int bx = (g.cells[0] + kBandBlock - 1) / kBandBlock, by = (g.cells[1] + kBandBlock - 1) / kBandBlock,
              bz = (g.cells[2] + kBandBlock - 1) / kBandBlock;

    // Single-threaded: SpatialIndex::forEachInBox marks balls in a shared array.
    std::vector<CellState> state(size_t(bx) * by * bz);
    std::vector<uint32_t> kept;
    for (int k = 0; k < bz; ++k)
        for (int j = 0; j < by; ++j)
            for (int i = 0; i < bx; ++i) {
                const int lo[3] = {i * kBandBlock, j * kBandBlock, k * kBandBlock};
                Box b;
                for (int a = 0; a < 3; ++a) {
                    b.lo[a] = box.lo[a] + lo[a] * spacing[a];
                    b.hi[a] = box.lo[a] + std::min(lo[a] + kBandBlock, g.cells[a]) * spacing[a];
                }
                kept.clear();
                field.index().forEachInBox(b, [&](uint32_t id) {
                    if (meetsInfluence(b, field.balls()[id]))
                        kept.push_back(id);
                });
                state[(size_t(k) * by + j) * bx + i] =
                    classify(inclusion(field, b, kept.data(), kept.size(), Criterion::Tight));
            }

    // A sample is evaluated when any block that holds it (up to eight share a corner) is undetermined.
    const size_t samples = size_t(nx) * ny * nz;
    std::vector<uint8_t> evaluate(samples, 0);
    std::vector<float> sign(samples, 1.0f);
    for (int k = 0; k < bz; ++k)
        for (int j = 0; j < by; ++j)
            for (int i = 0; i < bx; ++i) {
                const CellState st = state[(size_t(k) * by + j) * bx + i];
                const int i1 = std::min((i + 1) * kBandBlock, g.cells[0]),
                          j1 = std::min((j + 1) * kBandBlock, g.cells[1]),
                          k1 = std::min((k + 1) * kBandBlock, g.cells[2]);
                for (int z = k * kBandBlock; z <= k1; ++z)
                    for (int y = j * kBandBlock; y <= j1; ++y)
                        for (int x = i * kBandBlock; x <= i1; ++x) {
                            const size_t id = (size_t(z) * ny + y) * nx + x;
                            if (st == CellState::Undetermined)
                                evaluate[id] = 1;
                            else if (st == CellState::Inside)
                                sign[id] = -1.0f;
                        }
            }

    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(nx, ny, nz);
    image->SetOrigin(box.lo.x(), box.lo.y(), box.lo.z());
    image->SetSpacing(spacing);
    vtkNew<vtkDoubleArray> values;
    values->SetName("scalars");
    values->SetNumberOfTuples(vtkIdType(samples));
    double* out = values->GetPointer(0);
    std::atomic<uint64_t> count{0};
    tbb::parallel_for(tbb::blocked_range<int>(0, nz), [&](const tbb::blocked_range<int>& slabs) {
        uint64_t local = 0;
        for (int z = slabs.begin(); z != slabs.end(); ++z)
            for (int y = 0; y < ny; ++y)
                for (int x = 0; x < nx; ++x) {
                    const size_t id = (size_t(z) * ny + y) * nx + x;
                    if (evaluate[id]) {
                        out[id] = -field.value(Vec3(box.lo.x() + x * spacing[0], box.lo.y() + y * spacing[1],
                                                    box.lo.z() + z * spacing[2]));
                        ++local;
                    } else {
                        out[id] = sign[id];
                    }
                }
        count += local;
    });
    evaluations = count;
    image->GetPointData()->SetScalars(values);
    return image;
}

} // namespace

Isosurface extractIsosurface(const Field& field, const IsosurfaceOptions& options)
{
    Isosurface out;
    out.grid = sampleGrid(field.bounds(), options.grid);
    const SampleGrid& g = out.grid;
    const Box box = g.box();

    auto start = Clock::now();
    vtkSmartPointer<vtkImageData> image;
    if (options.narrowBand) {
        image = sampleNarrowBand(field, g, out.evaluations);
    } else {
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
        image = sample->GetOutput();
        out.evaluations = g.samples();
    }
    out.sampleSeconds = secondsSince(start);

    start = Clock::now();
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputData(image);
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
        start = Clock::now();
        fillNormals(field, out.mesh);
        out.evaluations += out.mesh.pointCount();
        out.normalSeconds = secondsSince(start);
    }
    return out;
}

} // namespace mv
