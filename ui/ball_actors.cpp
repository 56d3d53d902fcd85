#include "ui/ball_actors.h"

#include "ui/vtk_building.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

namespace mv::ui {

namespace {

constexpr double kCentreFraction = 0.09; // of the smallest radius
constexpr double kInfluenceOpacity = 0.18;
constexpr double kWireframeOpacity = 0.35;

vtkSmartPointer<vtkPolyData> sphereGlyphs(vtkPolyData* points, double radius, int theta, int phi, bool scaled)
{
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(radius);
    sphere->SetThetaResolution(theta);
    sphere->SetPhiResolution(phi);
    vtkNew<vtkGlyph3D> glyphs;
    glyphs->SetSourceConnection(sphere->GetOutputPort());
    glyphs->SetInputData(points);
    if (scaled) {
        glyphs->SetScaleModeToScaleByScalar();
        glyphs->SetScaleFactor(1.0);
        glyphs->SetColorModeToColorByScalar();
    } else {
        glyphs->ScalingOff();
    }
    glyphs->GeneratePointIdsOn();
    glyphs->Update();
    return glyphs->GetOutput();
}

} // namespace

BallActors::BallActors(vtkRenderer* renderer)
    : centres_(makeActor()), influence_(makeActor()), edges_(makeActor())
{
    for (vtkActor* a : {centres_.Get(), influence_.Get(), edges_.Get()})
        renderer->AddActor(a);
    edges_->GetProperty()->SetLineWidth(2.5);
    setColour(edges_, kEdgeColour);
    edges_->GetProperty()->LightingOff();
    influence_->GetProperty()->SetOpacity(kInfluenceOpacity);
    // Front faces only: half the blended fill, and the far side of a faint sphere adds nothing readable.
    influence_->GetProperty()->BackfaceCullingOn();
    influence_->GetProperty()->SetSpecular(0.2);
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

    vtkNew<vtkPoints> points;
    vtkNew<vtkDoubleArray> radius;
    radius->SetName("radius");
    auto colours = colourArray("colour");
    for (size_t i = 0; i < balls.size(); ++i) {
        points->InsertNextPoint(balls[i].center.x(), balls[i].center.y(), balls[i].center.z());
        radius->InsertNextValue(balls[i].radius);
        pushColour(colours, setColour(i < snapshot.setOf.size() ? snapshot.setOf[i] : 0));
    }
    vtkNew<vtkPolyData> centres;
    centres->SetPoints(points);
    centres->GetPointData()->AddArray(colours);
    setPolyInputColoured(centres_, sphereGlyphs(centres, centreRadius_, 16, 12, false));

    vtkNew<vtkPolyData> influence;
    influence->SetPoints(points);
    influence->GetPointData()->SetScalars(radius);
    influence->GetPointData()->AddArray(colours);
    setPolyInputColoured(influence_, sphereGlyphs(influence, 1.0, 24, 16, true));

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
    edges_->SetVisibility(layers[Layer::Edges]);
    vtkProperty* p = influence_->GetProperty();
    p->SetRepresentation(influenceWireframe ? VTK_WIREFRAME : VTK_SURFACE);
    p->SetOpacity(influenceWireframe ? kWireframeOpacity : kInfluenceOpacity);
    p->SetLighting(!influenceWireframe);
}

} // namespace mv::ui
