#include "ui/view/view_overlays.h"

#include "ui/view/layer.h"
#include "ui/view/palette.h"

#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mv::ui {

namespace {

constexpr size_t kMaxListedSets = 8;

struct Entry {
    std::string text;
    Rgb colour;
};

std::vector<Entry> legendEntries(const FrameSnapshot& snapshot, const LayerSet& layers, std::pair<int, int> levels)
{
    std::vector<Entry> entries;
    const auto& balls = snapshot.balls;
    if (layers[Layer::Centres] || layers[Layer::Influence]) {
        // A negative element is a set of its own in the graph, but it holds no liquid: it has its own entry.
        std::vector<size_t> liquid;
        for (size_t s = 0; s < snapshot.sets.size(); ++s)
            if (std::any_of(snapshot.sets[s].begin(), snapshot.sets[s].end(),
                            [&](auto b) { return size_t(b) >= balls.size() || !balls[size_t(b)].isNegative(); }))
                liquid.push_back(s);
        const size_t listed = std::min(liquid.size(), kMaxListedSets);
        for (size_t k = 0; k < listed; ++k) {
            const size_t s = liquid[k], n = snapshot.sets[s].size();
            entries.push_back(
                {"set " + std::to_string(s + 1) + " (" + std::to_string(n) + (n == 1 ? " ball)" : " balls)"),
                 setColour(s)});
        }
        if (liquid.size() > listed)
            entries.push_back({"... " + std::to_string(liquid.size() - listed) + " more sets", {0.5, 0.5, 0.5}});
        if (std::any_of(balls.begin(), balls.end(), [](const Ball& b) { return b.isNegative(); }))
            entries.push_back({"negative element: carves", kNegativeColour});
    }
    if (layers[Layer::Edges]) {
        const bool spheres =
            std::all_of(balls.begin(), balls.end(), [](const Ball& b) { return b.type() == Shape::Ball; });
        entries.push_back({spheres ? "edge: spheres overlap" : "edge: influence regions overlap", kEdgeColour});
    }
    if (layers[Layer::Octree]) {
        const auto [coarsest, finest] = levels;
        if (coarsest < finest) {
            entries.push_back(
                {"inside, level " + std::to_string(coarsest) + " (coarse)", insideShade(coarsest, coarsest, finest)});
            entries.push_back(
                {"inside, level " + std::to_string(finest) + " (fine)", insideShade(finest, coarsest, finest)});
        } else {
            entries.push_back({"inside cell", kInsideColour});
        }
        entries.push_back({"undetermined cell", kUndeterminedColour});
    }
    if (layers[Layer::OutsideCells])
        entries.push_back({"outside cell", kOutsideColour});
    if (layers[Layer::Surface] && snapshot.hasSurface)
        entries.push_back({"isosurface F = 0", kSurfaceColour});
    return entries;
}

// A filled square: reads as a colour swatch at any size.
vtkSmartPointer<vtkPolyData> swatch()
{
    auto symbol = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> corners;
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}})
        corners->InsertNextPoint(x, y, 0);
    vtkNew<vtkCellArray> square;
    const vtkIdType ids[4] = {0, 1, 2, 3};
    square->InsertNextCell(4, ids);
    symbol->SetPoints(corners);
    symbol->SetPolys(square);
    return symbol;
}

} // namespace

struct ViewOverlays::Internals {
    vtkRenderer* renderer;
    vtkNew<vtkLegendBoxActor> legend;
    vtkNew<vtkTextActor> caption;
    vtkNew<vtkTextActor> side;
    vtkSmartPointer<vtkPolyData> symbol = swatch();
    vtkNew<vtkCallbackCommand> onRender;
    unsigned long observer = 0;
    int placedWidth = -1, placedHeight = -1;
};

ViewOverlays::ViewOverlays(vtkRenderer* renderer) : d_(std::make_unique<Internals>())
{
    d_->renderer = renderer;
    renderer->AddActor2D(d_->legend);
    renderer->AddActor2D(d_->caption);
    renderer->AddActor2D(d_->side);
    vtkTextProperty* side = d_->side->GetTextProperty();
    side->SetColor(0.1, 0.1, 0.15);
    side->SetFontFamilyToCourier(); // the counts line up in columns
    side->SetJustificationToRight();
    side->SetVerticalJustificationToTop();
    // Over the cube's lines and the cells, the counts stay readable.
    side->SetBackgroundColor(1, 1, 1);
    side->SetBackgroundOpacity(0.8);
    d_->side->PickableOff();
    d_->side->VisibilityOff();
    vtkLegendBoxActor* legend = d_->legend;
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
    d_->caption->GetTextProperty()->SetColor(0.1, 0.1, 0.15);
    d_->caption->GetTextProperty()->SetBold(true);
    d_->caption->PickableOff();
    d_->onRender->SetClientData(this);
    d_->onRender->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
        auto* overlays = static_cast<ViewOverlays*>(self);
        const int* size = overlays->d_->renderer->GetSize();
        if (size[0] != overlays->d_->placedWidth || size[1] != overlays->d_->placedHeight)
            overlays->place();
    });
    d_->observer = renderer->AddObserver(vtkCommand::StartEvent, d_->onRender);
}

ViewOverlays::~ViewOverlays()
{
    d_->renderer->RemoveObserver(d_->observer);
}

void ViewOverlays::buildLegend(const FrameSnapshot& snapshot, const LayerSet& layers, std::pair<int, int> insideLevels)
{
    const std::vector<Entry> entries = legendEntries(snapshot, layers, insideLevels);
    d_->legend->SetNumberOfEntries(int(entries.size()));
    for (size_t i = 0; i < entries.size(); ++i) {
        double c[3] = {entries[i].colour[0], entries[i].colour[1], entries[i].colour[2]};
        d_->legend->SetEntry(int(i), d_->symbol, entries[i].text.c_str(), c);
    }
    d_->legend->SetVisibility(layers[Layer::Legend] && !entries.empty());
}

void ViewOverlays::setCaption(const std::string& text)
{
    d_->caption->SetInput(text.c_str());
}

void ViewOverlays::setSideText(const std::string& text)
{
    d_->side->SetInput(text.c_str());
    d_->side->SetVisibility(!text.empty());
}

void ViewOverlays::place()
{
    // The renderer's own size: it may be one viewport of several (criteria side by side).
    vtkRenderer* renderer = d_->renderer;
    const int* size = renderer->GetRenderWindow() ? renderer->GetSize() : nullptr;
    const int height = size && size[1] > 0 ? size[1] : 800;
    const int width = size && size[0] > 0 ? size[0] : 1000;
    if (size) {
        d_->placedWidth = size[0];
        d_->placedHeight = size[1];
    }
    // Text shrinks with a small view, but never past what a laptop's user reads without leaning in (13 px).
    const double fit = std::clamp(std::min(height / 800.0, width / 1100.0), 0.75, 1.5);
    const double scale = fontScale_ * fit;
    // The legend grows by half as much as the caption: on a projector it must stay readable, not take the view;
    // and it never shrinks, since its box scales its text to fit.
    const double legendScale = std::max(1.0, (1 + (fontScale_ - 1) / 2) * fit);
    vtkLegendBoxActor* legend = d_->legend;
    const int rows = std::max(1, legend->GetNumberOfEntries());
    // A fixed pixel height per entry keeps the legend's text the same size in every window.
    const double entryPixels = 18.0 * legendScale;
    legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
    legend->SetPosition(0.01, 0.02);
    legend->SetPosition2(std::min(0.5, 190.0 * legendScale / width), std::min(0.9, rows * entryPixels / height));
    vtkTextActor* caption = d_->caption;
    caption->GetTextProperty()->SetFontSize(int(std::lround(18 * scale)));
    caption->GetPositionCoordinate()->SetCoordinateSystemToViewport();
    const std::string text = caption->GetInput() ? caption->GetInput() : "";
    const int lines = 1 + int(std::count(text.begin(), text.end(), '\n'));
    caption->GetPositionCoordinate()->SetValue(12 * scale, height - (10 + 22 * lines) * scale);
    d_->side->GetTextProperty()->SetFontSize(int(std::lround(15 * scale)));
    d_->side->GetPositionCoordinate()->SetCoordinateSystemToViewport();
    d_->side->GetPositionCoordinate()->SetValue(width - 10 * scale, height - (14 + 22 * lines) * scale);
}

} // namespace mv::ui
