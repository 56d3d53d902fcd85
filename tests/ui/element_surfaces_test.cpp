// Planes, ellipsoids, cubes and negative elements in the influence layer: each surface lies on its element's
// region boundary {D = R} and spans the region's box, a click on a region far from its centre picks the
// element, and a negative element is drawn in its own colour, named in the legend.
#include "ui_test_support.h"

#include "ui/view/element_surfaces.h"
#include "ui/view/layer.h"
#include "ui/view/offscreen_render.h"
#include "ui/view/palette.h"
#include "ui/view/scene_view.h"
#include "ui/window/main_window.h"

#include <QFile>
#include <QImage>
#include <QTemporaryDir>

#include <vtkActor2D.h>
#include <vtkActor2DCollection.h>
#include <vtkDataArray.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace mv::ui {
namespace {

Ball element(Shape shape, const Vec3& centre, double radius, double density, const Vec3& size,
             const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity())
{
    Ball b{centre, radius, density};
    b.shape = shape;
    b.size = size;
    b.rotation = rotation.normalized();
    return b;
}

// D of docs/scene-format.md, from the rotation itself.
double distanceD(const Ball& b, const Vec3& p)
{
    if (b.type() == Shape::Capsule) {
        const double t = std::clamp((p - b.center).dot(b.axis) / b.axis.squaredNorm(), -1.0, 1.0);
        return (p - b.center - t * b.axis).norm();
    }
    const Vec3 local = b.rotation.conjugate() * (p - b.center);
    if (b.type() == Shape::Ellipsoid)
        return local.cwiseQuotient(b.size).norm();
    const Vec3 h = b.type() == Shape::Ball ? Vec3::Zero()
                                           : Vec3(b.size.x(), b.size.y(), b.type() == Shape::Plane ? 0 : b.size.z());
    return (local - local.cwiseMax(-h).cwiseMin(h)).norm();
}

// The region's extent from its centre along world axis a: a box's half sizes and R, or an ellipsoid's
// semi-axes R size_k, projected.
double regionHalfExtent(const Ball& b, int a)
{
    const Eigen::Matrix3d q = b.rotation.toRotationMatrix();
    double sum = 0, sumSq = 0;
    for (int k = 0; k < 3; ++k) {
        const double h = b.type() == Shape::Plane && k == 2 ? 0.0 : b.size[k];
        sum += std::fabs(q(a, k)) * h;
        sumSq += std::pow(q(a, k) * b.radius * b.size[k], 2);
    }
    return b.type() == Shape::Ellipsoid ? std::sqrt(sumSq) : sum + b.radius;
}

const Eigen::Quaterniond kTurn(0.9, 0.1, 0.2, 0.3);

TEST(ElementSurfaces, EachSurfaceLiesOnItsRegionsBoundaryAndSpansItsBox)
{
    for (const Ball& b : {element(Shape::Cube, Vec3(1, -2, 0.5), 0.6, 1.0, Vec3(1.2, 0.4, 0.3), kTurn),
                          element(Shape::Plane, Vec3(-1, 0, 2), 0.5, 1.0, Vec3(0.8, 1.5, 0), kTurn),
                          element(Shape::Ellipsoid, Vec3(0, 3, -1), 0.7, 1.0, Vec3(2, 0.6, 1.1), kTurn)}) {
        SCOPED_TRACE(toString(b.type()));
        const vtkSmartPointer<vtkPolyData> data =
            elementSurfaces({b}, {Rgb{0.2, 0.4, 0.6}}, 24, RegionDrawing::Element);
        ASSERT_GT(data->GetNumberOfPolys(), 0);
        ASSERT_NE(data->GetPointData()->GetArray("colour"), nullptr);
        ASSERT_NE(data->GetPointData()->GetNormals(), nullptr);
        Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
        for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
            double x[3], n[3];
            data->GetPoint(i, x);
            data->GetPointData()->GetNormals()->GetTuple(i, n);
            const Vec3 p(x[0], x[1], x[2]), normal(n[0], n[1], n[2]);
            EXPECT_NEAR(distanceD(b, p), b.radius, 1e-9) << p.transpose();
            // Outward: a step along the normal leaves the region, a step against it enters.
            EXPECT_GT(distanceD(b, p + 1e-3 * normal), b.radius);
            EXPECT_LT(distanceD(b, p - 1e-3 * normal), b.radius);
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        // Vertices on the boundary, so inside the region's box, and short of it by no more than the sag.
        for (int a = 0; a < 3; ++a) {
            const double half = regionHalfExtent(b, a), sag = 0.03 * b.radius * b.size.maxCoeff();
            EXPECT_GE(lo[a], b.center[a] - half - 1e-9);
            EXPECT_LE(lo[a], b.center[a] - half + sag);
            EXPECT_LE(hi[a], b.center[a] + half + 1e-9);
            EXPECT_GE(hi[a], b.center[a] + half - sag);
        }
    }
}

// Point balls are the glyphs', positive capsules the capsules'; every negative element, of any type, is drawn
// apart, outlined.
TEST(ElementSurfaces, EachDrawingTakesItsOwnElements)
{
    const std::vector<Ball> balls{Ball{Vec3::Zero(), 1, 1},
                                  Ball{Vec3::Zero(), 1, 1, Vec3(1, 0, 0)},
                                  element(Shape::Cube, Vec3::Zero(), 1, 1, Vec3(1, 1, 1)),
                                  Ball{Vec3(5, 0, 0), 0.5, -1},
                                  Ball{Vec3(0, 5, 0), 0.5, -1, Vec3(0, 1, 0)},
                                  element(Shape::Plane, Vec3(0, 0, 5), 0.5, -1, Vec3(1, 1, 0))};
    EXPECT_EQ(regionDrawing(balls[0]), RegionDrawing::Sphere);
    EXPECT_EQ(regionDrawing(balls[1]), RegionDrawing::Capsule);
    EXPECT_EQ(regionDrawing(balls[2]), RegionDrawing::Element);
    for (size_t i = 3; i < balls.size(); ++i)
        EXPECT_EQ(regionDrawing(balls[i]), RegionDrawing::Negative);
    const std::vector<Rgb> colours(balls.size(), Rgb{0, 0, 0});
    const vtkSmartPointer<vtkPolyData> elements = elementSurfaces(balls, colours, 12, RegionDrawing::Element);
    const vtkSmartPointer<vtkPolyData> negatives = elementSurfaces(balls, colours, 12, RegionDrawing::Negative);
    ASSERT_GT(elements->GetNumberOfPoints(), 0);
    EXPECT_EQ(negatives->GetNumberOfPoints(), 3 * elements->GetNumberOfPoints());
    // The negative elements' outlines: 5 parallels of 13 points and 12 meridians of 7 each, all on a negative
    // element's boundary (the capsule's at R from its segment).
    const vtkSmartPointer<vtkPolyData> outlines = elementOutlines(balls, 12, RegionDrawing::Negative);
    EXPECT_EQ(outlines->GetNumberOfLines(), 3 * (5 + 12));
    EXPECT_EQ(outlines->GetNumberOfPoints(), 3 * (5 * 13 + 12 * 7));
    EXPECT_EQ(outlines->GetNumberOfPolys(), 0);
    for (vtkIdType i = 0; i < outlines->GetNumberOfPoints(); ++i) {
        double x[3];
        outlines->GetPoint(i, x);
        const Vec3 p(x[0], x[1], x[2]);
        double d = INFINITY;
        for (size_t k = 3; k < balls.size(); ++k)
            d = std::min(d, std::fabs(distanceD(balls[k], p) - balls[k].radius));
        EXPECT_LT(d, 1e-9) << p.transpose();
    }
}

// The window, on a scene of one element of each type apart from the others.
QString writeElementsScene(const QTemporaryDir& dir)
{
    const QString path = dir.filePath("elements.json");
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(R"({"format": "metavol-scene", "version": 3, "kernel": "blender", "threshold": 0.6, "balls": [
      {"center": [0, 0, 0], "radius": 0.5, "density": 2, "type": "cube", "size": [1.6, 0.3, 0.3],
       "rotation": [0.9238795, 0, 0, 0.3826834]},
      {"center": [0, 5, 0], "radius": 0.4, "density": 2, "type": "plane", "size": [1.8, 0.6, 0]},
      {"center": [5, 0, 0], "radius": 0.6, "density": 2, "type": "ellipsoid", "size": [0.6, 0.6, 2.5]},
      {"center": [5, 5, 0], "radius": 0.8, "density": -1.5}]})");
    return path;
}

QPoint displayOf(vtkRenderer* renderer, const Vec3& p)
{
    renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    return QPoint(int(std::lround(d[0])), int(std::lround(d[1])));
}

TEST(ElementSurfaces, AClickOnARegionFarFromItsCentrePicksTheElement)
{
    test::ensureApplication();
    QTemporaryDir dir;
    MainWindow window;
    window.setQuietErrors(true);
    window.resize(1100, 700);
    window.show();
    ASSERT_TRUE(window.openScene(writeElementsScene(dir)));
    LayerSet layers = window.view().layers();
    layers[Layer::Influence] = true;
    window.view().setLayers(layers);
    window.view().render();
    vtkRenderer* renderer = window.view().renderer();
    const auto& balls = window.snapshot().balls;
    ASSERT_EQ(balls.size(), 4u);
    // Each point lies inside its element's region, past the sphere of R about its centre and far enough from
    // the centre on screen that no centre takes the click.
    const Vec3 onRegion[4] = {balls[0].center + balls[0].rotation * Vec3(1.7, 0, 0),
                              balls[1].center + Vec3(-1.9, 0.5, 0), balls[2].center + Vec3(0, 0, -1.3),
                              balls[3].center + Vec3(0, 0, 0.7)};
    for (int i = 0; i < 4; ++i) {
        SCOPED_TRACE(i);
        ASSERT_LT(distanceD(balls[size_t(i)], onRegion[i]), balls[size_t(i)].radius);
        const QPoint at = displayOf(renderer, onRegion[i]), centre = displayOf(renderer, balls[size_t(i)].center);
        EXPECT_GT(std::hypot(at.x() - centre.x(), at.y() - centre.y()), 12);
        EXPECT_EQ(window.view().pickBall(at.x(), at.y()), i);
    }
    // Over the plane's rectangle, where its reach sphere is but its region is not, nothing is picked (the ray
    // through it from the camera, above and in front, passes over the plane's far edge).
    const Vec3 beside = balls[1].center + Vec3(0, 0, 1.1);
    ASSERT_GT(distanceD(balls[1], beside), 1.5 * balls[1].radius);
    ASSERT_LT((beside - balls[1].center).norm(), balls[1].reach());
    const QPoint besidePixel = displayOf(renderer, beside);
    EXPECT_EQ(window.view().pickBall(besidePixel.x(), besidePixel.y()), -1);
}

// A negative ball beside a positive one, the influence layer alone: only the negative one's half of the
// picture has its colour, and the legend says what it is and lists no set for it.
TEST(ElementSurfaces, ANegativeElementIsDrawnInItsOwnColourAndNamedInTheLegend)
{
    test::ensureApplication();
    Scene scene;
    scene.kernel = "blender";
    scene.threshold = 0.6;
    scene.balls = {Ball{Vec3(-2, 0, 0), 1.0, 2.0}, element(Shape::Cube, Vec3(2, 0, 0), 0.6, -1.5, Vec3(0.4, 0.4, 0.4))};
    QTemporaryDir dir;
    const std::string png = dir.filePath("negative.png").toStdString();
    RenderRequest request;
    request.width = 600;
    request.height = 400;
    request.layers = parseLayers("influence");
    renderScenePng(scene, request, png);
    QImage image(QString::fromStdString(png));
    ASSERT_FALSE(image.isNull());
    // The negative colour's crimson, blended over the background: far more red and blue than green, which no
    // set's colour is, even the red and pink ones.
    auto near = [](QRgb p) { return qRed(p) - qGreen(p) > 90 && qBlue(p) - qGreen(p) > 40; };
    ASSERT_TRUE(
        near(qRgb(int(255 * kNegativeColour[0]), int(255 * kNegativeColour[1]), int(255 * kNegativeColour[2]))));
    for (size_t s = 0; s < 10; ++s)
        ASSERT_FALSE(near(qRgb(int(255 * setColour(s)[0]), int(255 * setColour(s)[1]), int(255 * setColour(s)[2]))));
    int left = 0, right = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            (x < image.width() / 2 ? left : right) += near(image.pixel(x, y)) ? 1 : 0;
    EXPECT_GT(right, 300) << "the negative cube's outline";
    EXPECT_EQ(left, 0) << "the positive ball wears its set's colour";

    vtkNew<vtkRenderWindow> renderWindow;
    renderWindow->SetOffScreenRendering(1);
    SceneView view;
    renderWindow->AddRenderer(view.renderer());
    FrameSnapshot snapshot;
    snapshot.balls = scene.balls;
    snapshot.sets = {{0}, {1}};
    snapshot.setOf = {0, 1};
    view.setSnapshot(scene, snapshot);
    view.render();
    vtkLegendBoxActor* legend = nullptr;
    vtkActor2DCollection* actors = view.renderer()->GetActors2D();
    actors->InitTraversal();
    while (vtkActor2D* a = actors->GetNextActor2D())
        if (auto* l = vtkLegendBoxActor::SafeDownCast(a))
            legend = l;
    ASSERT_NE(legend, nullptr);
    std::vector<std::string> entries;
    for (int i = 0; i < legend->GetNumberOfEntries(); ++i)
        entries.emplace_back(legend->GetEntryString(i));
    EXPECT_NE(std::find(entries.begin(), entries.end(), "set 1 (1 ball)"), entries.end());
    EXPECT_EQ(std::find(entries.begin(), entries.end(), "set 2 (1 ball)"), entries.end());
    EXPECT_TRUE(std::any_of(entries.begin(), entries.end(),
                            [](const std::string& e) { return e.find("negative") != std::string::npos; }));
}

} // namespace
} // namespace mv::ui
