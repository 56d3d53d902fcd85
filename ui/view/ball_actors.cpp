#include "ui/view/ball_actors.h"

#include "ui/view/capsule_surfaces.h"
#include "ui/view/element_surfaces.h"
#include "ui/view/layer.h"
#include "ui/view/vtk_building.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

namespace mv::ui {

namespace {

constexpr double kCentreFraction = 0.09; // of the smallest radius
constexpr double kInfluenceOpacity = 0.35;
constexpr double kWireframeOpacity = 0.35;
// A negative element's lines are its only drawing: opaque enough to read over the liquid.
constexpr double kNegativeOpacity = 0.75;
constexpr int kNegativeResolution = 12;
// How finely a frame's spheres and edges are drawn, by its ball count. On a software renderer (llvmpipe) a
// frame's cost follows its triangle count, and past a few hundred balls each centre is a few pixels wide:
// 10,000 centres at 8 x 6 are 800,000 triangles, at 6 x 4 under half as many, and a drag redraws them all.
struct Detail {
    int centreTheta, centrePhi, sphereTheta, spherePhi;
    double edgeWidth; // pixels; wide lines cost llvmpipe a quad each
};

Detail detailFor(size_t balls)
{
    constexpr size_t kManyBalls = 300, kCrowd = 600;
    if (balls <= kManyBalls)
        return {16, 12, 24, 16, 2.5};
    if (balls <= kCrowd)
        return {8, 6, 12, 8, 2.5};
    return {6, 4, 10, 6, 1.0};
}

// Instanced spheres, one per point of the mapper's input, coloured by the points' colours; the GPU
// (or llvmpipe) repeats one sphere instead of the CPU building a mesh of all of them at every frame.
vtkSmartPointer<vtkActor> glyphActor(vtkSphereSource* sphere, bool scaled)
{
    vtkNew<vtkGlyph3DMapper> mapper;
    mapper->SetSourceConnection(sphere->GetOutputPort());
    if (scaled) {
        mapper->SetScaleArray("radius");
        mapper->SetScaleModeToScaleByMagnitude();
        mapper->SetScaleFactor(1.0);
    } else {
        mapper->ScalingOff();
    }
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("colour");
    mapper->ScalarVisibilityOn();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

// The glyphs' input: one point per ball (per positive point ball with pointBallsOnly), with its radius and
// colour; points gets the centres.
vtkSmartPointer<vtkPolyData> centreGlyphs(const std::vector<Ball>& balls, const std::vector<Rgb>& colours,
                                          vtkPoints* points, bool pointBallsOnly)
{
    vtkNew<vtkDoubleArray> radius;
    radius->SetName("radius");
    auto colourValues = colourArray("colour");
    for (size_t i = 0; i < balls.size(); ++i) {
        if (pointBallsOnly && regionDrawing(balls[i]) != RegionDrawing::Sphere)
            continue;
        points->InsertNextPoint(balls[i].center.x(), balls[i].center.y(), balls[i].center.z());
        radius->InsertNextValue(balls[i].radius);
        pushColour(colourValues, colours[i]);
    }
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    data->GetPointData()->AddArray(colourValues);
    data->GetPointData()->AddArray(radius);
    return data;
}

void setResolution(vtkSphereSource* sphere, int theta, int phi)
{
    sphere->SetThetaResolution(theta);
    sphere->SetPhiResolution(phi);
}

// Capsules and the other elements in one polydata, for one actor: both have the same normals and colours.
vtkSmartPointer<vtkPolyData> shapeSurfaces(const std::vector<Ball>& balls, const std::vector<Rgb>& colours,
                                           int resolution)
{
    vtkNew<vtkAppendPolyData> both;
    both->AddInputData(capsuleSurfaces(balls, colours, resolution));
    both->AddInputData(elementSurfaces(balls, colours, resolution, RegionDrawing::Element));
    both->Update();
    return both->GetOutput();
}

} // namespace

BallActors::BallActors(vtkRenderer* renderer)
    : centreSphere_(vtkSmartPointer<vtkSphereSource>::New()), unitSphere_(vtkSmartPointer<vtkSphereSource>::New()),
      centres_(glyphActor(centreSphere_, false)), influence_(glyphActor(unitSphere_, true)), shapes_(makeActor()),
      negatives_(makeActor()), edges_(makeActor())
{
    unitSphere_->SetRadius(1.0);
    for (vtkActor* a : {centres_.Get(), influence_.Get(), shapes_.Get(), negatives_.Get(), edges_.Get()})
        renderer->AddActor(a);
    shapes_->SetVisibility(false);
    negatives_->SetVisibility(false);
    setColour(edges_, kEdgeColour);
    edges_->GetProperty()->LightingOff();
    influence_->GetProperty()->SetOpacity(kInfluenceOpacity);
    // Front faces only: half the blended fill, and the far side of a faint sphere adds nothing readable.
    influence_->GetProperty()->BackfaceCullingOn();
    influence_->GetProperty()->SetSpecular(0.2);
    shapes_->GetProperty()->DeepCopy(influence_->GetProperty());
    // A hole, not liquid: outlined in one colour of its own whatever the set, in either influence style.
    vtkProperty* negative = negatives_->GetProperty();
    negative->LightingOff();
    negative->SetOpacity(kNegativeOpacity);
    negative->SetLineWidth(1.5);
    setColour(negatives_, kNegativeColour);
    centres_->GetProperty()->SetSpecular(0.4);
    centres_->GetProperty()->SetSpecularPower(30);
}

void BallActors::build(const FrameSnapshot& snapshot)
{
    const auto& balls = snapshot.balls;
    double minR = balls.empty() ? 1.0 : balls[0].radius;
    for (const Ball& b : balls)
        minR = std::min(minR, b.radius);
    centreRadius_ = kCentreFraction * minR;
    centreSphere_->SetRadius(centreRadius_);
    const Detail detail = detailFor(balls.size());
    setResolution(centreSphere_, detail.centreTheta, detail.centrePhi);
    setResolution(unitSphere_, detail.sphereTheta, detail.spherePhi);
    edges_->GetProperty()->SetLineWidth(detail.edgeWidth);

    std::vector<Rgb> ballColours;
    for (size_t i = 0; i < balls.size(); ++i)
        ballColours.push_back(balls[i].isNegative() ? kNegativeColour
                                                    : setColour(i < snapshot.setOf.size() ? snapshot.setOf[i] : 0));
    vtkNew<vtkPoints> points;
    const vtkSmartPointer<vtkPolyData> centres = centreGlyphs(balls, ballColours, points, false);
    static_cast<vtkGlyph3DMapper*>(centres_->GetMapper())->SetInputData(centres);
    hasShapes_ = hasNegatives_ = false;
    for (const Ball& b : balls) {
        const RegionDrawing drawing = regionDrawing(b);
        hasShapes_ = hasShapes_ || drawing == RegionDrawing::Capsule || drawing == RegionDrawing::Element;
        hasNegatives_ = hasNegatives_ || drawing == RegionDrawing::Negative;
    }
    if (hasShapes_ || hasNegatives_) {
        // Every other element is drawn as its own region: the spheres' glyphs take the positive point balls only.
        vtkNew<vtkPoints> pointBalls;
        static_cast<vtkGlyph3DMapper*>(influence_->GetMapper())
            ->SetInputData(centreGlyphs(balls, ballColours, pointBalls, true));
    } else {
        static_cast<vtkGlyph3DMapper*>(influence_->GetMapper())->SetInputData(centres);
    }
    if (hasShapes_)
        setPolyInputColoured(shapes_, shapeSurfaces(balls, ballColours, detail.sphereTheta));
    if (hasNegatives_) {
        // Coarser than the surfaces: lines at the surfaces' resolution would fill the region in.
        setPolyInput(negatives_, elementOutlines(balls, kNegativeResolution, RegionDrawing::Negative));
        static_cast<vtkPolyDataMapper*>(negatives_->GetMapper())->ScalarVisibilityOff();
    }

    vtkNew<vtkCellArray> lines;
    for (const auto& [i, j] : snapshot.graph.edges) {
        const vtkIdType ids[2] = {vtkIdType(i), vtkIdType(j)};
        lines->InsertNextCell(2, ids);
    }
    vtkNew<vtkPolyData> edges;
    edges->SetPoints(points);
    edges->SetLines(lines);
    setPolyInput(edges_, edges);
}

void BallActors::show(const LayerSet& layers, bool influenceWireframe)
{
    centres_->SetVisibility(layers[Layer::Centres]);
    influence_->SetVisibility(layers[Layer::Influence]);
    shapes_->SetVisibility(hasShapes_ && layers[Layer::Influence]);
    negatives_->SetVisibility(hasNegatives_ && layers[Layer::Influence]);
    edges_->SetVisibility(layers[Layer::Edges]);
    for (vtkActor* a : {influence_.Get(), shapes_.Get()}) {
        vtkProperty* p = a->GetProperty();
        p->SetRepresentation(influenceWireframe ? VTK_WIREFRAME : VTK_SURFACE);
        p->SetOpacity(influenceWireframe ? kWireframeOpacity : kInfluenceOpacity);
        p->SetLighting(!influenceWireframe);
    }
}

} // namespace mv::ui
