// The stated error model of the extraction (mesh/extraction_error.h) against exact volumes: one ball alone is a
// sphere of radius s0 R (paper Sect. 2, docs/method.md).
#include "test_support.h"

#include "field/kernel.h"
#include "mesh/cgal_mesh_check.h"
#include "mesh/extraction_error.h"
#include "mesh/isosurface.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mv {
namespace {

class SphereErrorModel : public ::testing::TestWithParam<const char*> {};

// The expected error covers the true error at every resolution and is tight (within 30%); the leading term
// explains at least 98% of the error; and the corrected volume converges at order 3 or better, faster than
// the mesh's own h^2.
TEST_P(SphereErrorModel, Sect2ExpectedErrorCoversAndExplainsTheTrueError)
{
    const Scene scene = test::loadData(GetParam());
    const Field field = test::fieldOf(scene);
    const Ball& b = scene.balls.at(0);
    const double exact = test::singleBallVolume(kernelByName(scene.kernel), b.radius, b.density, scene.threshold);
    std::vector<double> edges, correctedErrors;
    for (int resolution : {16, 32, 64, 128}) {
        IsosurfaceOptions o;
        o.grid.resolution = resolution;
        const Isosurface s = extractIsosurface(field, o);
        const double v = *cgalMeshCheck(s.mesh).volume;
        const ExtractionError e = extractionError(field, s, v);
        const double error = std::abs(v - exact);
        SCOPED_TRACE("resolution " + std::to_string(resolution));
        EXPECT_LE(error, e.expected);
        EXPECT_LE(e.expected, 1.3 * error);
        EXPECT_LE(std::abs(v - e.signedEstimate - exact), 0.02 * error);
        EXPECT_LT(e.signedEstimate, 0); // a convex surface: the flat triangles lie inside it
        edges.push_back(s.grid.cellEdge);
        correctedErrors.push_back(std::abs(e.correctedVolume - exact));
    }
    EXPECT_GT(test::convergenceOrder(edges, correctedErrors), 3.0);
}

INSTANTIATE_TEST_SUITE_P(Kernels, SphereErrorModel,
                         ::testing::Values("sphere-murakami.json", "sphere-wyvill.json", "sphere-nishimura.json"));

// The chord term alone on a sphere is -(1/24) sum_edges |e|^2 / r per unit area, whatever the kernel: check it
// against that closed form computed from the mesh's own edges.
TEST(ExtractionError, Sect2ChordTermMatchesTheSphereClosedForm)
{
    const Field field({Ball{Vec3::Zero(), 1.0, 1.0}}, kernelByName("murakami"), 0.25);
    const double r = std::sqrt(1 - std::sqrt(0.25));
    IsosurfaceOptions o;
    o.grid.resolution = 40;
    const Isosurface s = extractIsosurface(field, o);
    const ExtractionError e = leadingExtractionError(field, s.mesh);
    double closedForm = 0;
    for (size_t t = 0; t < s.mesh.triangleCount(); ++t) {
        Vec3 p[3];
        for (int k = 0; k < 3; ++k) {
            const float* q = &s.mesh.points[3 * s.mesh.triangles[3 * t + k]];
            p[k] = Vec3(q[0], q[1], q[2]);
        }
        const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
        double edges = 0;
        for (int k = 0; k < 3; ++k) {
            // The corners are not exactly on the sphere: project them for the closed form's |e|^2 / r.
            const Vec3 a = p[k].normalized(), c = p[(k + 1) % 3].normalized();
            edges += (c - a).squaredNorm() * r;
        }
        closedForm -= area * edges / 24;
    }
    EXPECT_NEAR(e.chord, closedForm, 1e-2 * std::abs(closedForm));
}

} // namespace
} // namespace mv
