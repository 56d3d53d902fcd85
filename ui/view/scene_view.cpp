#include "ui/view/scene_view.h"

#include "field/region_ray.h"
#include "mesh/internal/vtk_conversion.h"
#include "ui/view/ball_actors.h"
#include "ui/view/layer.h"
#include "ui/view/octree_actors.h"
#include "ui/view/palette.h"
#include "ui/view/view_overlays.h"
#include "ui/view/vtk_building.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkClipPolyData.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mv::ui {

namespace {

std::string formatCaption(const Scene& scene, const FrameSnapshot& s)
{
    // A negative element is a set of its own in the graph; saying how many there are explains the count.
    const auto negatives = std::count_if(s.balls.begin(), s.balls.end(), [](const Ball& b) { return b.isNegative(); });
    char count[64] = "";
    if (negatives > 0)
        std::snprintf(count, sizeof count, " (%td negative)", negatives);
    char buf[320];
    std::snprintf(buf, sizeof buf, "%s  |  frame %d  |  %zu balls%s, %zu set%s",
                  scene.name.empty() ? "untitled scene" : scene.name.c_str(), s.frame, s.balls.size(), count,
                  s.sets.size(), s.sets.size() == 1 ? "" : "s");
    return buf;
}

vtkSmartPointer<vtkPolyData> outline(const Box& b)
{
    vtkNew<vtkOutlineSource> o;
    o->SetBounds(b.lo.x(), b.hi.x(), b.lo.y(), b.hi.y(), b.lo.z(), b.hi.z());
    o->Update();
    return o->GetOutput();
}

// Water: glossy, slightly see-through so the centres stay visible.
void styleWater(vtkProperty* p)
{
    p->SetColor(kSurfaceColour[0], kSurfaceColour[1], kSurfaceColour[2]);
    p->SetOpacity(0.72);
    p->SetAmbient(0.08);
    p->SetDiffuse(0.75);
    p->SetSpecular(0.7);
    p->SetSpecularPower(70);
    p->SetSpecularColor(1, 1, 1);
    p->SetInterpolationToPhong();
    p->BackfaceCullingOn();
}

} // namespace

struct SceneView::Internals {
    vtkNew<vtkRenderer> renderer;
    BallActors balls{renderer};
    OctreeActors octree{renderer};
    vtkSmartPointer<vtkActor> cube = makeActor();
    vtkSmartPointer<vtkActor> surface = makeActor();
    vtkSmartPointer<vtkActor> selectedBall = makeActor();
    vtkSmartPointer<vtkActor> selectedCell = makeActor();
    ViewOverlays overlays{renderer};
    vtkNew<vtkCellPicker> picker;

    Scene scene;
    FrameSnapshot snapshot;
    LayerSet layers;
    int depthLimit = 1 << 20;
    int selectedBallIndex = -1;
    int selectedCellIndex = -1;
    bool influenceWireframe = false;
    SectionPlane section;
    Box extent; // the balls' influence spheres: where a section can cut the liquid
    std::string userCaption;

    Internals()
    {
        renderer->SetBackground(0.97, 0.97, 0.98);
        renderer->SetBackground2(0.80, 0.84, 0.90);
        renderer->GradientBackgroundOn();
        // Plain alpha blending: depth peeling costs several passes on a software renderer (llvmpipe).
        renderer->UseDepthPeelingOff();
        for (vtkActor* a : {cube.Get(), surface.Get(), selectedBall.Get(), selectedCell.Get()}) {
            renderer->AddActor(a);
            a->PickableOff();
        }
        cube->GetProperty()->SetLineWidth(1.5);
        setColour(cube, kCubeColour);
        cube->GetProperty()->LightingOff();
        styleWater(surface->GetProperty());
        setColour(selectedBall, kSelectionColour);
        selectedBall->GetProperty()->SetOpacity(0.65);
        selectedCell->GetProperty()->SetLineWidth(4);
        selectedCell->GetProperty()->LightingOff();
        setColour(selectedCell, kSelectionColour);
        picker->SetTolerance(0.004);
    }

    void buildSurface()
    {
        vtkSmartPointer<vtkPolyData> mesh = toPolyData(snapshot.surface);
        if (section.enabled() && !extent.empty()) {
            // The liquid is cut where the cells are, so the section shows the surface's rim around them.
            vtkNew<vtkPlane> plane;
            double origin[3] = {0, 0, 0}, normal[3] = {0, 0, 0};
            origin[section.axis] = section.coordinate(extent);
            normal[section.axis] = section.keepHigh ? 1 : -1;
            plane->SetOrigin(origin);
            plane->SetNormal(normal);
            vtkNew<vtkClipPolyData> clip;
            clip->SetInputData(mesh);
            clip->SetClipFunction(plane);
            clip->Update();
            mesh = clip->GetOutput();
        }
        setPolyInput(surface, mesh);
        surface->GetMapper()->ScalarVisibilityOff();
        // A cut surface is open: its inner side shows through the cut, and culled it would leave a thin rim.
        surface->GetProperty()->SetBackfaceCulling(!section.enabled());
    }

    // The half hidden is the camera's, so that the cut faces face the viewer.
    void orientSection()
    {
        if (!section.enabled() || extent.empty())
            return;
        const double* eye = renderer->GetActiveCamera()->GetPosition();
        section.keepHigh = eye[section.axis] < section.coordinate(extent);
    }

    void buildSelection()
    {
        const bool ball = selectedBallIndex >= 0 && size_t(selectedBallIndex) < snapshot.balls.size();
        if (ball) {
            vtkNew<vtkSphereSource> s;
            const Vec3 c = snapshot.balls[size_t(selectedBallIndex)].center;
            s->SetCenter(c.x(), c.y(), c.z());
            s->SetRadius(balls.centreRadius() * 1.9);
            s->SetThetaResolution(20);
            s->SetPhiResolution(14);
            s->Update();
            setPolyInput(selectedBall, s->GetOutput());
        }
        selectedBall->SetVisibility(ball);
        const bool cell = selectedCellIndex >= 0 && size_t(selectedCellIndex) < snapshot.octree.cells.size();
        if (cell)
            setPolyInput(selectedCell, outline(snapshot.octree.cells[size_t(selectedCellIndex)].box));
        selectedCell->SetVisibility(cell);
    }

    void updateCaption() { overlays.setCaption(userCaption.empty() ? formatCaption(scene, snapshot) : userCaption); }

    void applyVisibility()
    {
        balls.show(layers, influenceWireframe);
        octree.show(layers);
        cube->SetVisibility(layers[Layer::Cube]);
        surface->SetVisibility(layers[Layer::Surface] && snapshot.hasSurface);
        overlays.buildLegend(snapshot, layers, insideLevels(snapshot.octree, depthLimit));
    }
};

SceneView::SceneView() : d_(std::make_unique<Internals>())
{
    d_->applyVisibility();
}

SceneView::~SceneView() = default;

void SceneView::setSnapshot(const Scene& scene, const FrameSnapshot& snapshot)
{
    d_->scene = scene;
    d_->snapshot = snapshot;
    d_->extent = influenceBounds(snapshot.balls);
    if (d_->selectedCellIndex >= int(snapshot.octree.cells.size()))
        d_->selectedCellIndex = -1;
    d_->balls.build(d_->snapshot);
    d_->orientSection();
    d_->octree.setCells(d_->snapshot.octree, d_->extent, d_->depthLimit);
    d_->octree.setSection(d_->section);
    setPolyInput(d_->cube, outline(d_->snapshot.octreeRoot));
    d_->buildSurface();
    d_->buildSelection();
    d_->updateCaption();
    d_->applyVisibility();
}

void SceneView::setLayers(const LayerSet& layers)
{
    d_->layers = layers;
    d_->applyVisibility();
}

const LayerSet& SceneView::layers() const
{
    return d_->layers;
}

void SceneView::setDepthLimit(int level)
{
    if (level == d_->depthLimit)
        return;
    d_->depthLimit = level;
    d_->octree.setCells(d_->snapshot.octree, d_->extent, level);
    d_->applyVisibility();
}

int SceneView::depthLimit() const
{
    return d_->depthLimit;
}

void SceneView::setInfluenceWireframe(bool wireframe)
{
    d_->influenceWireframe = wireframe;
    d_->applyVisibility();
}

void SceneView::setSection(const SectionPlane& section)
{
    if (section.axis == d_->section.axis && section.position == d_->section.position)
        return; // the criteria's views get the main view's section at every frame
    d_->section = section;
    d_->orientSection();
    d_->octree.setSection(d_->section);
    d_->buildSurface();
    d_->applyVisibility();
}

const SectionPlane& SceneView::section() const
{
    return d_->section;
}

void SceneView::setSelectedBall(int ball)
{
    d_->selectedBallIndex = ball;
    d_->buildSelection();
}

void SceneView::setSelectedCell(int cell)
{
    d_->selectedCellIndex = cell;
    d_->buildSelection();
}

void SceneView::setCaption(const std::string& caption)
{
    d_->userCaption = caption;
    d_->updateCaption();
}

void SceneView::setFontScale(double scale)
{
    d_->overlays.setFontScale(scale);
}

void SceneView::setSideText(const std::string& text)
{
    d_->overlays.setSideText(text);
}

void SceneView::resetCamera()
{
    vtkCamera* camera = d_->renderer->GetActiveCamera();
    const Box& b = d_->snapshot.octreeRoot;
    const Vec3 centre = b.empty() ? Vec3::Zero() : b.center();
    const double size = b.empty() ? 4.0 : std::max(1e-9, b.size().norm());
    // A three-quarter view from the front and above, z up: the paper's drops fall along -z.
    const Vec3 dir = Vec3(0.55, -1.6, 0.9).normalized();
    // A narrow viewport (one of three side by side) needs more distance for the same width.
    double aspect = 1.5;
    if (d_->renderer->GetRenderWindow()) {
        const int* px = d_->renderer->GetSize();
        if (px[0] > 0 && px[1] > 0)
            aspect = double(px[0]) / px[1];
    }
    const Vec3 eye = centre + dir * size * 1.55 * std::max(1.0, 1.3 / aspect);
    camera->SetFocalPoint(centre.x(), centre.y(), centre.z());
    camera->SetPosition(eye.x(), eye.y(), eye.z());
    camera->SetViewUp(0, 0, 1);
    camera->SetViewAngle(30);
    d_->renderer->ResetCameraClippingRange();
}

CameraPose SceneView::cameraPose() const
{
    vtkCamera* c = d_->renderer->GetActiveCamera();
    return {Vec3(c->GetPosition()), Vec3(c->GetFocalPoint()), Vec3(c->GetViewUp()), c->GetViewAngle()};
}

void SceneView::setCameraPose(const CameraPose& pose)
{
    vtkCamera* c = d_->renderer->GetActiveCamera();
    c->SetPosition(pose.position.data());
    c->SetFocalPoint(pose.focalPoint.data());
    c->SetViewUp(pose.viewUp.data());
    c->SetViewAngle(pose.viewAngle);
    d_->renderer->ResetCameraClippingRange();
}

vtkRenderer* SceneView::renderer() const
{
    return d_->renderer;
}

void SceneView::prepareRender()
{
    d_->overlays.place();
    d_->renderer->ResetCameraClippingRange();
}

void SceneView::render()
{
    prepareRender();
    if (vtkRenderWindow* w = d_->renderer->GetRenderWindow())
        w->Render();
}

int SceneView::pickBall(int x, int y) const
{
    // A click within kPickPixels of a drawn centre picks it, the centre nearest the eye among those, even
    // inside the surface or an influence sphere: a centre is what a user aims at. Elsewhere the mouse's ray
    // against the influence regions drawn, of every type and negative ones too (the spheres are instanced
    // glyphs, which a cell picker cannot see into), the nearest hit first.
    constexpr double kPickPixels = 8.0;
    vtkRenderer* r = d_->renderer;
    const auto& balls = d_->snapshot.balls;
    int best = -1;
    if (d_->layers[Layer::Centres]) {
        double nearestDepth = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < balls.size(); ++i) {
            const Vec3& c = balls[i].center;
            r->SetWorldPoint(c.x(), c.y(), c.z(), 1.0);
            r->WorldToDisplay();
            const double* d = r->GetDisplayPoint();
            if (std::hypot(d[0] - x, d[1] - y) <= kPickPixels && d[2] < nearestDepth) {
                nearestDepth = d[2];
                best = int(i);
            }
        }
        if (best >= 0)
            return best;
    }
    if (!d_->layers[Layer::Influence])
        return -1;
    const auto world = [r](double x, double y, double depth) -> Vec3 {
        r->SetDisplayPoint(x, y, depth);
        r->DisplayToWorld();
        const double* p = r->GetWorldPoint();
        return Vec3(p[0], p[1], p[2]) / (p[3] != 0 ? p[3] : 1.0);
    };
    const Vec3 from = world(x, y, 0), to = world(x, y, 1);
    const Vec3 dir = (to - from).normalized();
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < balls.size(); ++i)
        if (const double t = rayEntersRegion(from, dir, balls[i]); t < nearest) {
            nearest = t;
            best = int(i);
        }
    return best;
}

double SceneView::worldPerPixel(const Vec3& at) const
{
    return mv::ui::worldPerPixel(d_->renderer, at);
}

int SceneView::pickCell(int x, int y) const
{
    vtkCellPicker* picker = d_->picker;
    picker->InitializePickList();
    for (vtkActor* a : d_->octree.actors())
        picker->AddPickList(a);
    picker->PickFromListOn();
    if (!picker->Pick(x, y, 0, d_->renderer))
        return -1;
    return d_->octree.cellAt(picker->GetActor(), picker->GetCellId());
}

} // namespace mv::ui
