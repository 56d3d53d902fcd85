// Extraction (vtkSampleFunction + vtkFlyingEdges3D) and the CGAL volume against the exact volume of one ball
// (paper Sect. 2: one ball alone is a sphere of radius s0 R; docs/method.md).
#include "test_support.h"

#include "bench/baselines/vtk_pipeline_volume.h"
#include "error.h"
#include "field/kernel.h"
#include "mesh/cgal_mesh_check.h"
#include "mesh/isosurface.h"
#include "mesh/mass_properties.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cmath>
#include <vector>

namespace mv {
namespace {

Isosurface extract(const Field& field, int resolution, bool normals = false)
{
    IsosurfaceOptions o;
    o.grid.resolution = resolution;
    o.normals = normals;
    return extractIsosurface(field, o);
}

class SingleBallSphere : public ::testing::TestWithParam<const char*> {};

// The CGAL volume of the mesh of one ball converges to the exact sphere's volume at second order in the cell
// edge (linear interpolation on the edges and flat triangles both err by O(h^2) per unit area).
TEST_P(SingleBallSphere, Sect2CgalVolumeConvergesAtSecondOrder)
{
    const Scene scene = test::loadData(GetParam());
    const Field field = test::fieldOf(scene);
    const Ball& b = scene.balls.at(0);
    const double exact = test::singleBallVolume(kernelByName(scene.kernel), b.radius, b.density, scene.threshold);
    std::vector<double> edges, errors;
    for (int resolution : {16, 32, 64, 128}) {
        const Isosurface s = extract(field, resolution);
        const CgalMeshCheck check = cgalMeshCheck(s.mesh);
        ASSERT_TRUE(check.closed) << "resolution " << resolution;
        ASSERT_EQ(check.components, 1u);
        edges.push_back(s.grid.cellEdge);
        errors.push_back(std::abs(*check.volume - exact) / exact);
    }
    const double order = test::convergenceOrder(edges, errors);
    EXPECT_GT(order, 1.7) << "errors " << errors[0] << " " << errors[1] << " " << errors[2] << " " << errors[3];
    EXPECT_LT(order, 2.4);
    EXPECT_LT(errors.back(), 2e-3);
}

INSTANTIATE_TEST_SUITE_P(Kernels, SingleBallSphere,
                         ::testing::Values("sphere-murakami.json", "sphere-wyvill.json", "sphere-nishimura.json"));

// The triangles face outwards: CGAL's signed volume is positive, and the normals from -grad F agree with the
// triangles' own orientation.
TEST(Isosurface, Sect2TrianglesAndNormalsFaceOutwards)
{
    const Field field = test::fieldOf(test::loadData("fig3-five-balls.json"));
    const Isosurface s = extract(field, 48, true);
    ASSERT_TRUE(s.mesh.isValid());
    ASSERT_TRUE(s.mesh.hasNormals());
    const CgalMeshCheck check = cgalMeshCheck(s.mesh);
    ASSERT_TRUE(check.volume.has_value());
    EXPECT_GT(*check.volume, 0);
    size_t agreeing = 0;
    for (size_t t = 0; t < s.mesh.triangleCount(); ++t) {
        const uint32_t* c = &s.mesh.triangles[3 * t];
        Vec3 p[3];
        Vec3 n = Vec3::Zero();
        for (int k = 0; k < 3; ++k) {
            p[k] = Vec3(s.mesh.points[3 * c[k]], s.mesh.points[3 * c[k] + 1], s.mesh.points[3 * c[k] + 2]);
            n += Vec3(s.mesh.normals[3 * c[k]], s.mesh.normals[3 * c[k] + 1], s.mesh.normals[3 * c[k] + 2]);
        }
        if ((p[1] - p[0]).cross(p[2] - p[0]).dot(n) > 0)
            ++agreeing;
    }
    EXPECT_EQ(agreeing, s.mesh.triangleCount());
}

// The mesh is the same, point for point, with one thread or several.
TEST(Isosurface, IdenticalForAnyThreadCount)
{
    const Field field = test::fieldOf(test::loadData("drops-38.json"));
    TriangleMesh one, many;
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        one = extract(field, 64, true).mesh;
    }
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 4);
        many = extract(field, 64, true).mesh;
    }
    EXPECT_EQ(one.points, many.points);
    EXPECT_EQ(one.triangles, many.triangles);
    EXPECT_EQ(one.normals, many.normals);
}

// Sampling only the blocks the tight inclusion (Sect. 3.2) cannot certify gives the same triangles, with far
// fewer field evaluations.
TEST(Isosurface, Sect3_2NarrowBandGivesTheSameMeshWithFewerEvaluations)
{
    for (const char* name : {"drops-38.json", "fig3-five-balls.json", "blob-1000.json"}) {
        const Scene scene = test::loadData(name);
        const Field field(scene.ballsAtFrame(scene.animation.frames / 2), kernelByName(scene.kernel), scene.threshold);
        IsosurfaceOptions o;
        o.grid.resolution = 64;
        const Isosurface full = extractIsosurface(field, o);
        o.narrowBand = true;
        const Isosurface band = extractIsosurface(field, o);
        SCOPED_TRACE(name);
        ASSERT_EQ(band.mesh.triangles, full.mesh.triangles);
        ASSERT_EQ(band.mesh.points.size(), full.mesh.points.size());
        for (size_t k = 0; k < full.mesh.points.size(); ++k)
            ASSERT_NEAR(band.mesh.points[k], full.mesh.points[k], 1e-6 * full.grid.cellEdge);
        EXPECT_EQ(full.evaluations, full.grid.samples());
        EXPECT_LT(band.evaluations, full.evaluations / 2);
    }
}

TEST(Isosurface, EmptyLiquidGivesAnEmptyClosedMesh)
{
    // T0 above the field's maximum: F < 0 everywhere.
    const Field field({Ball{Vec3::Zero(), 1.0, 0.5}}, kernelByName("murakami"), 0.75);
    const Isosurface s = extract(field, 16);
    EXPECT_EQ(s.mesh.triangleCount(), 0u);
    const CgalMeshCheck check = cgalMeshCheck(s.mesh);
    EXPECT_TRUE(check.closed);
    EXPECT_EQ(check.components, 0u);
    EXPECT_EQ(*check.volume, 0.0);
    EXPECT_EQ(massProperties(s.mesh).volume, 0.0);
}

TEST(SampleGrid, PadsEverySideAndRefusesWhatPassesTheBudget)
{
    const Box bounds{Vec3(-1, -2, -0.5), Vec3(1, 2, 0.5)};
    SampleGridOptions o;
    o.resolution = 66;
    const SampleGrid g = sampleGrid(bounds, o);
    EXPECT_EQ(g.cells[1], 66);
    EXPECT_DOUBLE_EQ(g.cellEdge, 4.0 / 64);
    for (int a = 0; a < 3; ++a) {
        EXPECT_LE(g.box().lo[a], bounds.lo[a] - g.cellEdge * (1 - 1e-9));
        EXPECT_GE(g.box().hi[a], bounds.hi[a] + g.cellEdge * (1 - 1e-9));
    }
    o.resolution = 3;
    EXPECT_THROW(sampleGrid(bounds, o), InputError);
    o.resolution = 4000;
    EXPECT_THROW(sampleGrid(bounds, o), BudgetRefused);
}

// The plain VTK pipeline (metavol_volume_bench's baseline) measures what the module's extraction and
// vtkMassProperties do.
TEST(VtkPipelineVolume, MatchesExtractionAndMassProperties)
{
    const Scene scene = test::loadData("sphere-murakami.json");
    const Field field = test::fieldOf(scene);
    const VtkPipelineVolume v = vtkPipelineVolume(field, 64);
    const Isosurface s = extract(field, 64);
    EXPECT_EQ(v.triangles, s.mesh.triangleCount());
    EXPECT_NEAR(v.volume, massProperties(s.mesh).volume, 1e-12 * v.volume);
    EXPECT_EQ(v.evaluations, s.grid.samples());
    const double exact = test::singleBallVolume(kernelByName("murakami"), 1.0, 1.0, 0.25);
    EXPECT_NEAR(v.volume, exact, 1e-2 * exact);
}

} // namespace
} // namespace mv
