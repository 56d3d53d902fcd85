#include "ui/panels/volume_plot.h"

#include "ui/view/palette.h"

#include <QVBoxLayout>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <map>

namespace mv::ui {

struct VolumePlot::Internals {
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkContextView> view;
    vtkNew<vtkChartXY> chart;
    std::shared_ptr<const FrameSeries> series;
    int frame = 0;
    std::vector<Line> lines;
};

VolumePlot::VolumePlot(QWidget* parent)
    : QWidget(parent), d_(std::make_unique<Internals>()), widget_(new QVTKOpenGLNativeWidget(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(widget_);
    widget_->setRenderWindow(d_->window);
    d_->window->SetMultiSamples(0);
    d_->view->SetRenderWindow(d_->window);
    d_->view->SetInteractor(widget_->interactor());
    d_->view->GetRenderer()->SetBackground(1, 1, 1);
    d_->view->GetScene()->AddItem(d_->chart);
    d_->chart->SetShowLegend(true);
    d_->chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    d_->chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::CENTER);
    d_->chart->GetLegend()->SetInline(false); // beside the plot, never over the lines
    d_->chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("frame");
    d_->chart->GetAxis(vtkAxis::LEFT)->SetTitle("volume");
    d_->chart->SetTitle("Volume over time");
    setMinimumHeight(180);
}

VolumePlot::~VolumePlot() = default;

void VolumePlot::setSeries(std::shared_ptr<const FrameSeries> series)
{
    d_->series = std::move(series);
    rebuild();
}

void VolumePlot::clear()
{
    d_->series.reset();
    rebuild();
}

void VolumePlot::setFrame(int frame)
{
    if (frame == d_->frame)
        return;
    d_->frame = frame;
    rebuild();
}

const std::vector<VolumePlot::Line>& VolumePlot::lines() const
{
    return d_->lines;
}

namespace {

// One plotted series: its name and values, and how it is drawn.
struct Spec {
    VolumePlot::Line line;
    Rgb colour;
    float width;
    int style;
};

// The total target, the preserved total and the unpreserved one, per frame.
std::vector<Spec> totalSpecs(const FrameSeries& s)
{
    Spec target{{"target (sum of sets)", {}}, {0.1, 0.1, 0.1}, 2.0f, vtkPen::DASH_LINE};
    Spec reached{{std::string("reached, ") + toString(s.options.mode) + " preservation", {}},
                 {0.16, 0.42, 0.80},
                 2.5f,
                 vtkPen::SOLID_LINE};
    Spec none{{"without preservation", {}}, {0.85, 0.25, 0.2}, 2.0f, vtkPen::SOLID_LINE};
    for (size_t f = 0; f < s.preserved.size(); ++f) {
        target.line.y.push_back(s.preserved[f].totalTarget);
        reached.line.y.push_back(s.preserved[f].totalVolume);
        none.line.y.push_back(f < s.unpreserved.size() ? s.unpreserved[f].totalVolume : 0.0);
    }
    return {target, reached, none};
}

// The sets of the shown frame (up to six), named by their smallest ball and followed through the frames by it.
void addSetSpecs(const FrameSeries& s, size_t frame, std::vector<Spec>& specs)
{
    const auto& shownSets = s.preserved[frame].sets;
    if (shownSets.size() <= 1)
        return;
    for (size_t k = 0; k < shownSets.size() && k < 6; ++k) {
        const uint32_t key = shownSets[k].balls.front();
        Spec set{{"set of ball " + std::to_string(key), {}}, setColour(k), 1.5f, vtkPen::SOLID_LINE};
        for (const FrameResult& fr : s.preserved)
            set.line.y.push_back(key < fr.balls.size() ? fr.sets[fr.balls[key].set].volume : 0.0);
        specs.push_back(set);
    }
}

// Column 0: the frame; column i + 1: specs[i]'s values.
void fillTable(vtkTable* table, const std::vector<Spec>& specs, size_t frames)
{
    vtkNew<vtkDoubleArray> x;
    x->SetName("frame");
    table->AddColumn(x);
    for (const Spec& spec : specs) {
        vtkNew<vtkDoubleArray> column;
        column->SetName(spec.line.name.c_str());
        table->AddColumn(column);
    }
    table->SetNumberOfRows(vtkIdType(frames));
    for (size_t f = 0; f < frames; ++f) {
        table->SetValue(vtkIdType(f), 0, double(f));
        for (size_t i = 0; i < specs.size(); ++i)
            table->SetValue(vtkIdType(f), vtkIdType(i) + 1, specs[i].line.y[f]);
    }
}

// The frame axis spans the frames; one frame gets a unit either side instead of VTK's +-1e-7.
void setFrameAxis(vtkAxis* frames, size_t n)
{
    if (n >= 2) {
        frames->SetBehavior(vtkAxis::AUTO);
        frames->SetNumberOfTicks(-1);
    } else {
        frames->SetBehavior(vtkAxis::FIXED);
        frames->SetRange(-1, 1);
        frames->SetNumberOfTicks(3);
    }
}

// The shown frame, as a vertical bar from the lowest to the highest value of every series.
void addFrameMarker(vtkChartXY* chart, const std::vector<Spec>& specs, size_t frame)
{
    double lo = 1e300, hi = -1e300;
    for (const Spec& sp : specs)
        for (double v : sp.line.y) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    vtkNew<vtkTable> marker;
    vtkNew<vtkDoubleArray> mx, my;
    mx->SetName("x");
    my->SetName("shown frame");
    marker->AddColumn(mx);
    marker->AddColumn(my);
    marker->SetNumberOfRows(2);
    marker->SetValue(0, 0, double(frame));
    marker->SetValue(1, 0, double(frame));
    marker->SetValue(0, 1, lo);
    marker->SetValue(1, 1, hi);
    vtkPlot* bar = chart->AddPlot(vtkChart::LINE);
    bar->SetInputData(marker, 0, 1);
    bar->SetColor(0.5, 0.5, 0.5);
    bar->SetWidth(1.0);
}

} // namespace

void VolumePlot::rebuild()
{
    d_->chart->ClearPlots();
    d_->lines.clear();
    const FrameSeries* s = d_->series.get();
    if (!s || s->preserved.empty()) {
        d_->window->Render();
        return;
    }
    const size_t n = s->preserved.size();
    const size_t frame = size_t(std::clamp(d_->frame, 0, int(n) - 1));
    std::vector<Spec> specs = totalSpecs(*s);
    addSetSpecs(*s, frame, specs);
    vtkNew<vtkTable> table;
    fillTable(table, specs, n);
    setFrameAxis(d_->chart->GetAxis(vtkAxis::BOTTOM), n);
    // A scene of one frame has one value per series: a point each (a line needs two).
    const int kind = n >= 2 ? vtkChart::LINE : vtkChart::POINTS;
    for (size_t i = 0; i < specs.size(); ++i) {
        vtkPlot* line = d_->chart->AddPlot(kind);
        line->SetInputData(table, 0, vtkIdType(i) + 1);
        const Rgb& c = specs[i].colour;
        line->SetColor(c[0], c[1], c[2]);
        line->SetWidth(specs[i].width);
        line->GetPen()->SetLineType(specs[i].style);
        d_->lines.push_back(specs[i].line);
    }
    addFrameMarker(d_->chart, specs, frame);
    d_->window->Render();
}

} // namespace mv::ui
