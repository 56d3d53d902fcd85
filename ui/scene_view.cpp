#include "ui/scene_view.h"

#include "ui/palette.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkCubeSource.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mv::ui {

namespace {

vtkSmartPointer<vtkUnsignedCharArray> colourArray(const char* name)
{
    auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(3);
    return a;
}

void pushColour(vtkUnsignedCharArray* a, const Rgb& c)
{
    const unsigned char v[3] = {static_cast<unsigned char>(std::lround(c[0] * 255)),
                                static_cast<unsigned char>(std::lround(c[1] * 255)),
                                static_cast<unsigned char>(std::lround(c[2] * 255))};
    a->InsertNextTypedTuple(v);
}

// The 8 corners of a box in VTK hexahedron order.
std::array<Vec3, 8> corners(const Box& b)
{
    return {Vec3(b.lo.x(), b.lo.y(), b.lo.z()), Vec3(b.hi.x(), b.lo.y(), b.lo.z()), Vec3(b.hi.x(), b.hi.y(), b.lo.z()),
            Vec3(b.lo.x(), b.hi.y(), b.lo.z()), Vec3(b.lo.x(), b.lo.y(), b.hi.z()), Vec3(b.hi.x(), b.lo.y(), b.hi.z()),
            Vec3(b.hi.x(), b.hi.y(), b.hi.z()), Vec3(b.lo.x(), b.hi.y(), b.hi.z())};
}

constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                               {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data = nullptr)
{
    vtkNew<vtkPolyDataMapper> mapper;
    if (data)
        mapper->SetInputData(data);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

void setColour(vtkActor* a, const Rgb& c) { a->GetProperty()->SetColor(c[0], c[1], c[2]); }

std::string formatCaption(const Scene& scene, const FrameSnapshot& s)
{
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s  |  frame %d  |  %zu balls, %zu set%s",
                  scene.name.empty() ? "untitled scene" : scene.name.c_str(), s.frame, s.balls.size(), s.sets.size(),
                  s.sets.size() == 1 ? "" : "s");
    return buf;
}

} // namespace

struct SceneView::Internals {
    vtkNew<vtkRenderer> renderer;
    vtkSmartPointer<vtkActor> centres = makeActor();
    vtkSmartPointer<vtkActor> influence = makeActor();
    vtkSmartPointer<vtkActor> edges = makeActor();
    vtkSmartPointer<vtkActor> insideCells = makeActor();
    vtkSmartPointer<vtkActor> wireCells = makeActor();
    vtkSmartPointer<vtkActor> outsideCells = makeActor();
    vtkSmartPointer<vtkActor> cube = makeActor();
    vtkSmartPointer<vtkActor> surface = makeActor();
    vtkSmartPointer<vtkActor> selectedBall = makeActor();
    vtkSmartPointer<vtkActor> selectedCell = makeActor();
    vtkNew<vtkLegendBoxActor> legend;
    vtkNew<vtkTextActor> caption;
    vtkNew<vtkCellPicker> picker;

    Scene scene;
    FrameSnapshot snapshot;
    LayerSet layers;
    int depthLimit = 1 << 20;
    int selectedBallIndex = -1;
    int selectedCellIndex = -1;
    bool influenceWireframe = false;
    double fontScale = 1.0;
    std::string userCaption;
    double glyphRadius = 0.1;
    bool octreeDirty = true;
    // Polydata cell -> octree cell, per octree actor, for picking.
    std::vector<int> insideFaceCell, wireLineCell, outsideLineCell;

    Internals()
    {
        renderer->SetBackground(0.97, 0.97, 0.98);
        renderer->SetBackground2(0.80, 0.84, 0.90);
        renderer->GradientBackgroundOn();
        // Plain alpha blending: depth peeling costs several passes on a software renderer (llvmpipe).
        renderer->UseDepthPeelingOff();
        for (vtkActor* a : {centres.Get(), influence.Get(), edges.Get(), insideCells.Get(), wireCells.Get(),
                            outsideCells.Get(), cube.Get(), surface.Get(), selectedBall.Get(), selectedCell.Get()})
            renderer->AddActor(a);
        renderer->AddActor2D(legend);
        renderer->AddActor2D(caption);

        edges->GetProperty()->SetLineWidth(2.5);
        setColour(edges, kEdgeColour);
        edges->GetProperty()->LightingOff();
        cube->GetProperty()->SetLineWidth(1.5);
        setColour(cube, kCubeColour);
        cube->GetProperty()->LightingOff();
        cube->PickableOff();
        influence->GetProperty()->SetOpacity(0.18);
        // Front faces only: half the blended fill, and the far side of a faint sphere adds nothing readable.
        influence->GetProperty()->BackfaceCullingOn();
        influence->GetProperty()->SetSpecular(0.2);
        centres->GetProperty()->SetSpecular(0.4);
        centres->GetProperty()->SetSpecularPower(30);
        insideCells->GetProperty()->SetEdgeVisibility(true);
        insideCells->GetProperty()->SetEdgeColor(0.08, 0.22, 0.45);
        setColour(insideCells, kInsideColour);
        wireCells->GetProperty()->SetLineWidth(1.5);
        wireCells->GetProperty()->LightingOff();
        setColour(wireCells, kUndeterminedColour);
        outsideCells->GetProperty()->SetOpacity(0.5);
        outsideCells->GetProperty()->LightingOff();
        setColour(outsideCells, kOutsideColour);
        // Water: a cool blue, glossy, slightly see-through so the centres stay visible.
        {
            vtkProperty* p = surface->GetProperty();
            p->SetColor(0.30, 0.58, 0.92);
            p->SetOpacity(0.72);
            p->SetAmbient(0.08);
            p->SetDiffuse(0.75);
            p->SetSpecular(0.7);
            p->SetSpecularPower(70);
            p->SetSpecularColor(1, 1, 1);
            p->SetInterpolationToPhong();
            p->BackfaceCullingOn();
        }
        surface->PickableOff();
        setColour(selectedBall, kSelectionColour);
        selectedBall->GetProperty()->SetOpacity(0.65);
        selectedBall->PickableOff();
        selectedCell->GetProperty()->SetLineWidth(4);
        selectedCell->GetProperty()->LightingOff();
        setColour(selectedCell, kSelectionColour);
        selectedCell->PickableOff();

        legend->SetBorder(true);
        legend->SetBox(true);
        legend->GetBoxProperty()->SetColor(1, 1, 1);
        legend->SetBackgroundColor(1, 1, 1);
        legend->SetBackgroundOpacity(0.85);
        legend->UseBackgroundOn();
        legend->GetEntryTextProperty()->SetColor(0.1, 0.1, 0.1);
        legend->GetEntryTextProperty()->SetShadow(false);
        legend->GetEntryTextProperty()->SetBold(false);
        legend->PickableOff();
        caption->GetTextProperty()->SetColor(0.1, 0.1, 0.15);
        caption->GetTextProperty()->SetBold(true);
        caption->PickableOff();
        picker->SetTolerance(0.004);
    }

    void buildBalls()
    {
        const auto& balls = snapshot.balls;
        double minR = 1.0;
        if (!balls.empty()) {
            minR = balls[0].radius;
            for (const Ball& b : balls)
                minR = std::min(minR, b.radius);
        }
        glyphRadius = 0.09 * minR;

        vtkNew<vtkPoints> points;
        vtkNew<vtkDoubleArray> radius;
        radius->SetName("radius");
        auto colours = colourArray("colour");
        for (size_t i = 0; i < balls.size(); ++i) {
            points->InsertNextPoint(balls[i].center.x(), balls[i].center.y(), balls[i].center.z());
            radius->InsertNextValue(balls[i].radius);
            pushColour(colours, setColour(i < snapshot.setOf.size() ? snapshot.setOf[i] : 0));
        }
        vtkNew<vtkPolyData> centresData;
        centresData->SetPoints(points);
        centresData->GetPointData()->AddArray(colours);

        vtkNew<vtkSphereSource> small;
        small->SetRadius(glyphRadius);
        small->SetThetaResolution(16);
        small->SetPhiResolution(12);
        vtkNew<vtkGlyph3D> centreGlyphs;
        centreGlyphs->SetSourceConnection(small->GetOutputPort());
        centreGlyphs->SetInputData(centresData);
        centreGlyphs->ScalingOff();
        centreGlyphs->GeneratePointIdsOn();
        centreGlyphs->Update();
        setMapperColours(centres, centreGlyphs->GetOutput());

        vtkNew<vtkPolyData> influenceData;
        influenceData->SetPoints(points);
        influenceData->GetPointData()->SetScalars(radius);
        influenceData->GetPointData()->AddArray(colours);
        vtkNew<vtkSphereSource> unit;
        unit->SetRadius(1.0);
        unit->SetThetaResolution(24);
        unit->SetPhiResolution(16);
        vtkNew<vtkGlyph3D> influenceGlyphs;
        influenceGlyphs->SetSourceConnection(unit->GetOutputPort());
        influenceGlyphs->SetInputData(influenceData);
        influenceGlyphs->SetScaleModeToScaleByScalar();
        influenceGlyphs->SetScaleFactor(1.0);
        influenceGlyphs->SetColorModeToColorByScalar();
        influenceGlyphs->GeneratePointIdsOn();
        influenceGlyphs->Update();
        setMapperColours(influence, influenceGlyphs->GetOutput());

        vtkNew<vtkCellArray> lines;
        for (const auto& [i, j] : snapshot.graph.edges) {
            const vtkIdType ids[2] = {vtkIdType(i), vtkIdType(j)};
            lines->InsertNextCell(2, ids);
        }
        vtkNew<vtkPolyData> edgeData;
        edgeData->SetPoints(points);
        edgeData->SetLines(lines);
        static_cast<vtkPolyDataMapper*>(edges->GetMapper())->SetInputData(edgeData);
    }

    static void setMapperColours(vtkActor* actor, vtkPolyData* data)
    {
        auto* mapper = static_cast<vtkPolyDataMapper*>(actor->GetMapper());
        mapper->SetInputData(data);
        mapper->SetScalarModeToUsePointFieldData();
        mapper->SelectColorArray("colour");
        mapper->SetColorModeToDirectScalars();
        mapper->ScalarVisibilityOn();
    }

    void buildOctree()
    {
        // Tens of thousands of cells: built only while a layer shows them (a drag redraws at every move).
        octreeDirty = !(layers[Layer::Octree] || layers[Layer::OutsideCells]);
        if (octreeDirty)
            return;
        vtkNew<vtkPoints> facePoints, linePoints, outsidePoints;
        vtkNew<vtkCellArray> faces, lines, outsideLines;
        insideFaceCell.clear();
        wireLineCell.clear();
        outsideLineCell.clear();
        const auto& cells = snapshot.octree.cells;
        for (size_t k = 0; k < cells.size(); ++k) {
            const OctreeCell& c = cells[k];
            if (c.level > depthLimit)
                continue;
            const bool frontier = c.state == CellState::Undetermined && (!c.split || c.level == depthLimit);
            const bool inside = c.state == CellState::Inside;
            const bool outside = c.state == CellState::Outside;
            if (!frontier && !inside && !outside)
                continue;
            const auto p = corners(c.box);
            if (inside) {
                const vtkIdType base = facePoints->GetNumberOfPoints();
                for (const Vec3& v : p)
                    facePoints->InsertNextPoint(v.data());
                for (const auto& f : kFaces) {
                    const vtkIdType ids[4] = {base + f[0], base + f[1], base + f[2], base + f[3]};
                    faces->InsertNextCell(4, ids);
                    insideFaceCell.push_back(int(k));
                }
            } else {
                vtkPoints* pts = frontier ? linePoints.Get() : outsidePoints.Get();
                vtkCellArray* arr = frontier ? lines.Get() : outsideLines.Get();
                auto& map = frontier ? wireLineCell : outsideLineCell;
                const vtkIdType base = pts->GetNumberOfPoints();
                for (const Vec3& v : p)
                    pts->InsertNextPoint(v.data());
                for (const auto& e : kEdges) {
                    const vtkIdType ids[2] = {base + e[0], base + e[1]};
                    arr->InsertNextCell(2, ids);
                    map.push_back(int(k));
                }
            }
        }
        vtkNew<vtkPolyData> faceData, lineData, outsideData;
        faceData->SetPoints(facePoints);
        faceData->SetPolys(faces);
        lineData->SetPoints(linePoints);
        lineData->SetLines(lines);
        outsideData->SetPoints(outsidePoints);
        outsideData->SetLines(outsideLines);
        static_cast<vtkPolyDataMapper*>(insideCells->GetMapper())->SetInputData(faceData);
        static_cast<vtkPolyDataMapper*>(wireCells->GetMapper())->SetInputData(lineData);
        static_cast<vtkPolyDataMapper*>(outsideCells->GetMapper())->SetInputData(outsideData);
    }

    void buildSurface()
    {
        vtkNew<vtkPolyData> mesh;
        vtkNew<vtkPoints> points;
        vtkNew<vtkCellArray> triangles;
        const auto& p = snapshot.surfacePoints;
        points->SetDataTypeToFloat();
        points->SetNumberOfPoints(vtkIdType(p.size() / 3));
        for (size_t i = 0; i < p.size() / 3; ++i)
            points->SetPoint(vtkIdType(i), p[3 * i], p[3 * i + 1], p[3 * i + 2]);
        const auto& t = snapshot.surfaceTriangles;
        for (size_t i = 0; i + 2 < t.size(); i += 3) {
            const vtkIdType ids[3] = {vtkIdType(t[i]), vtkIdType(t[i + 1]), vtkIdType(t[i + 2])};
            triangles->InsertNextCell(3, ids);
        }
        mesh->SetPoints(points);
        mesh->SetPolys(triangles);
        if (snapshot.surfaceNormals.size() == p.size() && !p.empty()) {
            vtkNew<vtkFloatArray> normals;
            normals->SetName("normals");
            normals->SetNumberOfComponents(3);
            normals->SetNumberOfTuples(vtkIdType(p.size() / 3));
            for (size_t i = 0; i < p.size(); ++i)
                normals->SetValue(vtkIdType(i), snapshot.surfaceNormals[i]);
            mesh->GetPointData()->SetNormals(normals);
        }
        auto* mapper = static_cast<vtkPolyDataMapper*>(surface->GetMapper());
        mapper->SetInputData(mesh);
        mapper->ScalarVisibilityOff();
    }

    void buildCube()
    {
        vtkNew<vtkOutlineSource> outline;
        const Box& b = snapshot.octreeRoot;
        outline->SetBounds(b.lo.x(), b.hi.x(), b.lo.y(), b.hi.y(), b.lo.z(), b.hi.z());
        outline->Update();
        static_cast<vtkPolyDataMapper*>(cube->GetMapper())->SetInputData(outline->GetOutput());
    }

    void buildSelection()
    {
        if (selectedBallIndex >= 0 && size_t(selectedBallIndex) < snapshot.balls.size()) {
            vtkNew<vtkSphereSource> s;
            const Vec3 c = snapshot.balls[size_t(selectedBallIndex)].center;
            s->SetCenter(c.x(), c.y(), c.z());
            s->SetRadius(glyphRadius * 1.9);
            s->SetThetaResolution(20);
            s->SetPhiResolution(14);
            s->Update();
            static_cast<vtkPolyDataMapper*>(selectedBall->GetMapper())->SetInputData(s->GetOutput());
            selectedBall->VisibilityOn();
        } else {
            selectedBall->VisibilityOff();
        }
        if (selectedCellIndex >= 0 && size_t(selectedCellIndex) < snapshot.octree.cells.size()) {
            vtkNew<vtkOutlineSource> o;
            const Box& b = snapshot.octree.cells[size_t(selectedCellIndex)].box;
            o->SetBounds(b.lo.x(), b.hi.x(), b.lo.y(), b.hi.y(), b.lo.z(), b.hi.z());
            o->Update();
            static_cast<vtkPolyDataMapper*>(selectedCell->GetMapper())->SetInputData(o->GetOutput());
            selectedCell->VisibilityOn();
        } else {
            selectedCell->VisibilityOff();
        }
    }

    void buildLegend()
    {
        struct Entry {
            std::string text;
            Rgb colour;
        };
        std::vector<Entry> entries;
        const size_t shownSets = std::min<size_t>(snapshot.sets.size(), 8);
        if (layers[Layer::Centres] || layers[Layer::Influence]) {
            for (size_t s = 0; s < shownSets; ++s) {
                const auto& set = snapshot.sets[s];
                std::string text = "set " + std::to_string(s + 1) + " (" + std::to_string(set.size()) +
                                   (set.size() == 1 ? " ball)" : " balls)");
                entries.push_back({text, setColour(s)});
            }
            if (snapshot.sets.size() > shownSets)
                entries.push_back({"... " + std::to_string(snapshot.sets.size() - shownSets) + " more sets",
                                   {0.5, 0.5, 0.5}});
        }
        if (layers[Layer::Edges])
            entries.push_back({"edge: spheres overlap", kEdgeColour});
        if (layers[Layer::Octree]) {
            entries.push_back({"inside cell", kInsideColour});
            entries.push_back({"undetermined cell", kUndeterminedColour});
        }
        if (layers[Layer::OutsideCells])
            entries.push_back({"outside cell", kOutsideColour});
        if (layers[Layer::Surface] && snapshot.hasSurface)
            entries.push_back({"isosurface F = 0", {0.30, 0.58, 0.92}});
        legend->SetNumberOfEntries(int(entries.size()));
        // A filled square: reads as a colour swatch at any size.
        vtkNew<vtkPolyData> symbol;
        vtkNew<vtkPoints> corners;
        for (const auto& [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}})
            corners->InsertNextPoint(x, y, 0);
        vtkNew<vtkCellArray> square;
        const vtkIdType ids[4] = {0, 1, 2, 3};
        square->InsertNextCell(4, ids);
        symbol->SetPoints(corners);
        symbol->SetPolys(square);
        for (size_t i = 0; i < entries.size(); ++i) {
            double c[3] = {entries[i].colour[0], entries[i].colour[1], entries[i].colour[2]};
            legend->SetEntry(int(i), symbol, entries[i].text.c_str(), c);
        }
        legend->SetVisibility(layers[Layer::Legend] && !entries.empty());
    }

    void placeOverlays()
    {
        // The renderer's own size: it may be one viewport of several (criteria side by side).
        const int* size = renderer->GetRenderWindow() ? renderer->GetSize() : nullptr;
        const int height = size && size[1] > 0 ? size[1] : 800;
        const int width = size && size[0] > 0 ? size[0] : 1000;
        // Overlays keep their share of a small picture (a thumbnail, a test baseline) and grow on a projector.
        const double scale = fontScale * std::clamp(std::min(height / 800.0, width / 1100.0), 0.45, 1.0);
        const int rows = std::max(1, legend->GetNumberOfEntries());
        // A fixed pixel height per entry keeps the legend's text the same size in every window.
        const double entryPixels = 22.0 * scale;
        const double h = std::min(0.9, rows * entryPixels / height);
        legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
        legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
        legend->SetPosition(0.01, 0.02);
        legend->SetPosition2(std::min(0.5, 230.0 * scale / width), h);
        caption->GetTextProperty()->SetFontSize(int(std::lround(18 * scale)));
        caption->GetPositionCoordinate()->SetCoordinateSystemToViewport();
        const std::string text = caption->GetInput() ? caption->GetInput() : "";
        const int lines = 1 + int(std::count(text.begin(), text.end(), '\n'));
        caption->GetPositionCoordinate()->SetValue(12 * scale, height - (10 + 22 * lines) * scale);
    }

    void applyVisibility()
    {
        if (octreeDirty && (layers[Layer::Octree] || layers[Layer::OutsideCells]))
            buildOctree();
        centres->SetVisibility(layers[Layer::Centres]);
        influence->SetVisibility(layers[Layer::Influence]);
        edges->SetVisibility(layers[Layer::Edges]);
        insideCells->SetVisibility(layers[Layer::Octree]);
        wireCells->SetVisibility(layers[Layer::Octree]);
        outsideCells->SetVisibility(layers[Layer::OutsideCells]);
        cube->SetVisibility(layers[Layer::Cube]);
        surface->SetVisibility(layers[Layer::Surface] && snapshot.hasSurface);
        auto* p = influence->GetProperty();
        p->SetRepresentation(influenceWireframe ? VTK_WIREFRAME : VTK_SURFACE);
        p->SetOpacity(influenceWireframe ? 0.35 : 0.18);
        p->SetLighting(!influenceWireframe);
        buildLegend();
    }
};

SceneView::SceneView() : d_(std::make_unique<Internals>()) { d_->applyVisibility(); }

SceneView::~SceneView() = default;

void SceneView::setSnapshot(const Scene& scene, const FrameSnapshot& snapshot)
{
    d_->scene = scene;
    d_->snapshot = snapshot;
    if (d_->selectedCellIndex >= int(snapshot.octree.cells.size()))
        d_->selectedCellIndex = -1;
    d_->buildBalls();
    d_->buildOctree();
    d_->buildCube();
    d_->buildSurface();
    d_->buildSelection();
    d_->caption->SetInput(d_->userCaption.empty() ? formatCaption(scene, snapshot).c_str() : d_->userCaption.c_str());
    d_->applyVisibility();
}

void SceneView::setLayers(const LayerSet& layers)
{
    d_->layers = layers;
    d_->applyVisibility();
}

const LayerSet& SceneView::layers() const { return d_->layers; }

void SceneView::setDepthLimit(int level)
{
    if (level == d_->depthLimit)
        return;
    d_->depthLimit = level;
    d_->buildOctree();
}

int SceneView::depthLimit() const { return d_->depthLimit; }

void SceneView::setInfluenceWireframe(bool wireframe)
{
    d_->influenceWireframe = wireframe;
    d_->applyVisibility();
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
    d_->caption->SetInput(caption.empty() ? formatCaption(d_->scene, d_->snapshot).c_str() : caption.c_str());
}

void SceneView::setFontScale(double scale) { d_->fontScale = scale; }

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

vtkRenderer* SceneView::renderer() const { return d_->renderer; }

void SceneView::prepareRender()
{
    d_->placeOverlays();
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
    d_->picker->InitializePickList();
    d_->picker->AddPickList(d_->centres);
    d_->picker->AddPickList(d_->influence);
    d_->picker->PickFromListOn();
    if (!d_->picker->Pick(x, y, 0, d_->renderer))
        return -1;
    const Vec3 p(d_->picker->GetPickPosition());
    const auto& balls = d_->snapshot.balls;
    int best = -1;
    double bestGap = 1e300;
    const bool onCentre = d_->picker->GetActor() == d_->centres.Get();
    for (size_t i = 0; i < balls.size(); ++i) {
        const double r = (p - balls[i].center).norm();
        const double gap = onCentre ? r : std::abs(r - balls[i].radius);
        if (gap < bestGap) {
            bestGap = gap;
            best = int(i);
        }
    }
    return best;
}

int SceneView::pickCell(int x, int y) const
{
    d_->picker->InitializePickList();
    d_->picker->AddPickList(d_->insideCells);
    d_->picker->AddPickList(d_->wireCells);
    d_->picker->AddPickList(d_->outsideCells);
    d_->picker->PickFromListOn();
    if (!d_->picker->Pick(x, y, 0, d_->renderer))
        return -1;
    const vtkIdType id = d_->picker->GetCellId();
    const vtkActor* a = d_->picker->GetActor();
    const std::vector<int>* map = a == d_->insideCells.Get() ? &d_->insideFaceCell
                                  : a == d_->wireCells.Get() ? &d_->wireLineCell
                                  : a == d_->outsideCells.Get() ? &d_->outsideLineCell
                                                                : nullptr;
    if (!map || id < 0 || size_t(id) >= map->size())
        return -1;
    return (*map)[size_t(id)];
}

} // namespace mv::ui
