// Capsules drawn as capsules: the capsule surfaces lie at R from their segment, turned onto the
// axis, and the window picks a capsule where it is drawn.
#include "ui_test_support.h"

#include "ui/view/capsule_surfaces.h"
#include "ui/view/layer.h"
#include "ui/window/main_window.h"

#include <vtkRenderer.h>

#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>

namespace mv::ui {
namespace {

double segmentDistance(const Ball& b, const Vec3& p)
{
    const double t = std::clamp((p - b.center).dot(b.axis) / b.axis.squaredNorm(), -1.0, 1.0);
    return (p - b.center - t * b.axis).norm();
}

TEST(CapsuleSurfaces, EveryPointIsAtRFromTheSegmentAndTheBoxIsTheCapsules)
{
    const std::vector<Ball> balls{Ball{Vec3(0.5, -1, 2), 0.7, 1.0, Vec3(0.6, 0.8, -0.4)},
                                  Ball{Vec3(3, 3, 3), 0.5, 1.0}, // a point ball: not drawn here
                                  Ball{Vec3(-2, 0, 0), 0.4, 1.0, Vec3(-1.5, 0, 0)}};
    const std::vector<Rgb> colours(3, Rgb{0.2, 0.4, 0.6});
    const vtkSmartPointer<vtkPolyData> data = capsuleSurfaces(balls, colours, 24);
    ASSERT_GT(data->GetNumberOfPoints(), 0);
    ASSERT_NE(data->GetPointData()->GetArray("colour"), nullptr);
    EXPECT_EQ(data->GetPointData()->GetArray("colour")->GetNumberOfTuples(), data->GetNumberOfPoints());
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
        double x[3];
        data->GetPoint(i, x);
        const Vec3 p(x[0], x[1], x[2]);
        const double d = std::min(segmentDistance(balls[0], p), segmentDistance(balls[2], p));
        const double r = segmentDistance(balls[0], p) < segmentDistance(balls[2], p) ? 0.7 : 0.4;
        EXPECT_NEAR(d, r, 1e-5 * r) << p.transpose();
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    // The union of the two capsules' boxes, c +- (|a_k| + R), up to the tessellation's sag.
    const Vec3 wantLo = (balls[0].center - balls[0].axis.cwiseAbs() - Vec3::Constant(0.7))
                            .cwiseMin(balls[2].center - balls[2].axis.cwiseAbs() - Vec3::Constant(0.4));
    const Vec3 wantHi = (balls[0].center + balls[0].axis.cwiseAbs() + Vec3::Constant(0.7))
                            .cwiseMax(balls[2].center + balls[2].axis.cwiseAbs() + Vec3::Constant(0.4));
    for (int a = 0; a < 3; ++a) {
        EXPECT_GE(lo[a], wantLo[a] - 1e-6);
        EXPECT_LE(lo[a], wantLo[a] + 0.02);
        EXPECT_LE(hi[a], wantHi[a] + 1e-6);
        EXPECT_GE(hi[a], wantHi[a] - 0.02);
    }
}

TEST(CapsuleSurfaces, NoCapsulesGiveAnEmptySurface)
{
    const vtkSmartPointer<vtkPolyData> data = capsuleSurfaces({Ball{}}, {Rgb{0, 0, 0}}, 12);
    EXPECT_EQ(data->GetNumberOfPoints(), 0);
}

// A click on a capsule's end, outside the sphere of R about its centre, picks the capsule.
TEST(CapsuleSurfaces, AClickOnACapsulesEndPicksIt)
{
    test::ensureApplication();
    MainWindow window;
    window.setQuietErrors(true);
    window.resize(1100, 700);
    window.show();
    ASSERT_TRUE(window.openScene(test::dataFile("capsules.json")));
    window.view().render();
    vtkRenderer* renderer = window.view().renderer();
    const Ball& bar = window.snapshot().balls[0];
    ASSERT_TRUE(bar.isCapsule());
    const Vec3 end = bar.center - 1.3 * bar.axis; // past the segment's end, 0.45 inside the cap
    renderer->SetWorldPoint(end.x(), end.y(), end.z(), 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    const int x = int(d[0]), y = int(d[1]);
    EXPECT_EQ(window.view().pickBall(x, y), -1); // the influence layer is off: only centres take clicks
    LayerSet layers = window.view().layers();
    layers[Layer::Influence] = true;
    window.view().setLayers(layers);
    window.view().render();
    EXPECT_EQ(window.view().pickBall(x, y), 0);
}

} // namespace
} // namespace mv::ui
