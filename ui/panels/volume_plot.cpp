#include "ui/panels/volume_plot.h"

#include "ui/frame/number_format.h"
#include "ui/view/palette.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkAxis.h>
#include <vtkCallbackCommand.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace mv::ui {

struct VolumePlot::Internals {
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkContextView> view;
    vtkNew<vtkChartXY> chart;
    vtkNew<vtkCallbackCommand> mouseMoved;
    std::shared_ptr<const FrameSeries> series;
    int frame = 0;
    std::vector<uint32_t> setOf;
    PlotView shown = PlotView::Volume;
    std::vector<Line> lines;
};

namespace {

// Chart text a laptop's user reads without leaning in.
constexpr int kChartFontPixels = 14;
constexpr int kMinimumPlotHeight = 200;

} // namespace

VolumePlot::VolumePlot(QWidget* parent)
    : QWidget(parent), d_(std::make_unique<Internals>()), view_(new QComboBox(this)), status_(new QLabel(this)),
      readout_(new QLabel(this)), widget_(new QVTKOpenGLNativeWidget(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* top = new QHBoxLayout;
    view_->setObjectName("plotView");
    view_->addItem("volume", int(PlotView::Volume));
    view_->addItem("drift from target (%)", int(PlotView::Drift));
    view_->setToolTip("volume: the totals themselves; drift: each line's relative distance from its target, in "
                      "percent, with every set of the shown frame");
    status_->setObjectName("plotStatus");
    status_->hide();
    top->addWidget(new QLabel("Show", this));
    top->addWidget(view_);
    top->addWidget(status_, 1);
    layout->addLayout(top);
    layout->addWidget(widget_, 1);
    readout_->setObjectName("plotReadout");
    readout_->setWordWrap(true);
    layout->addWidget(readout_);
    widget_->setRenderWindow(d_->window);
    d_->window->SetMultiSamples(0);
    d_->view->SetRenderWindow(d_->window);
    d_->view->SetInteractor(widget_->interactor());
    d_->view->GetRenderer()->SetBackground(1, 1, 1);
    d_->view->GetScene()->AddItem(d_->chart);
    d_->chart->SetShowLegend(true);
    d_->chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    d_->chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    d_->chart->GetLegend()->SetInline(true); // over the plot's corner: beside it, it squeezed a narrow dock's plot
    d_->chart->GetLegend()->GetLabelProperties()->SetFontSize(kChartFontPixels);
    for (int axis : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
        d_->chart->GetAxis(axis)->GetLabelProperties()->SetFontSize(kChartFontPixels);
        d_->chart->GetAxis(axis)->GetTitleProperties()->SetFontSize(kChartFontPixels);
    }
    d_->chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("frame");
    d_->chart->GetAxis(vtkAxis::LEFT)->SetTitle("volume");
    d_->mouseMoved->SetClientData(this);
    d_->mouseMoved->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
        auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
        static_cast<VolumePlot*>(self)->hover(interactor->GetEventPosition()[0]);
    });
    widget_->interactor()->AddObserver(vtkCommand::MouseMoveEvent, d_->mouseMoved);
    connect(view_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { setView(PlotView(view_->currentData().toInt())); });
    setMinimumHeight(kMinimumPlotHeight);
}

VolumePlot::~VolumePlot() = default;

void VolumePlot::setSeries(std::shared_ptr<const FrameSeries> series)
{
    d_->series = std::move(series);
    status_->hide();
    rebuild();
}

void VolumePlot::clear()
{
    d_->series.reset();
    status_->hide();
    rebuild();
}

void VolumePlot::computing(int done, int total)
{
    if (d_->series) {
        d_->series.reset(); // an edited scene's frames: the old lines would show the scene before the edit
        rebuild();
    }
    status_->setText(QString("<b>computing frames %1 / %2</b>").arg(done).arg(total));
    status_->show();
}

void VolumePlot::setFrame(int frame, const std::vector<uint32_t>& setOf)
{
    if (frame == d_->frame && setOf == d_->setOf)
        return;
    d_->frame = frame;
    d_->setOf = setOf;
    rebuild();
}

void VolumePlot::setView(PlotView view)
{
    if (view_->currentData().toInt() != int(view))
        view_->setCurrentIndex(view_->findData(int(view))); // comes back here
    if (view == d_->shown)
        return;
    d_->shown = view;
    rebuild();
}

QString VolumePlot::readout(int frame) const
{
    if (d_->lines.empty() || frame < 0 || size_t(frame) >= d_->lines.front().y.size())
        return {};
    const bool drift = d_->shown == PlotView::Drift;
    QStringList parts;
    for (const Line& line : d_->lines)
        parts << QString("%1 %2%3").arg(QString::fromStdString(line.name), humanText(line.y[size_t(frame)], 4),
                                        drift ? " %" : "");
    return QString("<b>frame %1</b>: ").arg(frame) + parts.join(" \u00b7 ");
}

void VolumePlot::hover(int x)
{
    vtkAxis* frames = d_->chart->GetAxis(vtkAxis::BOTTOM);
    const float left = d_->chart->GetPoint1()[0], right = d_->chart->GetPoint2()[0];
    if (d_->lines.empty() || right <= left)
        return;
    const double at =
        frames->GetMinimum() + (x - left) / (right - left) * (frames->GetMaximum() - frames->GetMinimum());
    const int last = int(d_->lines.front().y.size()) - 1;
    const int frame = std::clamp(int(std::lround(at)), 0, last);
    readout_->setText(readout(frame));
}

const std::vector<VolumePlot::Line>& VolumePlot::lines() const
{
    return d_->lines;
}

namespace {

// Column 0: the frame; column i + 1: specs[i]'s values.
void fillTable(vtkTable* table, const std::vector<PlotLine>& specs, size_t frames)
{
    vtkNew<vtkDoubleArray> x;
    x->SetName("frame");
    table->AddColumn(x);
    for (const PlotLine& spec : specs) {
        vtkNew<vtkDoubleArray> column;
        column->SetName(spec.name.c_str());
        table->AddColumn(column);
    }
    table->SetNumberOfRows(vtkIdType(frames));
    for (size_t f = 0; f < frames; ++f) {
        table->SetValue(vtkIdType(f), 0, double(f));
        for (size_t i = 0; i < specs.size(); ++i)
            table->SetValue(vtkIdType(f), vtkIdType(i) + 1, specs[i].y[f]);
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
void addFrameMarker(vtkChartXY* chart, const std::vector<PlotLine>& specs, size_t frame)
{
    double lo = 1e300, hi = -1e300;
    for (const PlotLine& sp : specs)
        for (double v : sp.y) {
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
        readout_->clear();
        d_->window->Render();
        return;
    }
    const size_t n = s->preserved.size();
    const size_t frame = size_t(std::clamp(d_->frame, 0, int(n) - 1));
    const std::vector<PlotLine> specs = plotLines(*s, frame, d_->setOf, d_->shown);
    vtkNew<vtkTable> table;
    fillTable(table, specs, n);
    setFrameAxis(d_->chart->GetAxis(vtkAxis::BOTTOM), n);
    d_->chart->GetAxis(vtkAxis::LEFT)->SetTitle(d_->shown == PlotView::Drift ? "drift from target (%)" : "volume");
    // A scene of one frame has one value per series: a point each (a line needs two).
    const int kind = n >= 2 ? vtkChart::LINE : vtkChart::POINTS;
    const auto draw = [&](size_t i) {
        vtkPlot* line = d_->chart->AddPlot(kind);
        line->SetInputData(table, 0, vtkIdType(i) + 1);
        const Rgb& c = specs[i].colour;
        line->SetColor(c[0], c[1], c[2]);
        line->SetWidth(specs[i].width);
        line->GetPen()->SetLineType(specs[i].style);
    };
    // The target last, so that it is drawn over the line that meets it.
    for (size_t i = 0; i < specs.size(); ++i)
        if (!specs[i].target)
            draw(i);
    for (size_t i = 0; i < specs.size(); ++i)
        if (specs[i].target)
            draw(i);
    for (const PlotLine& spec : specs)
        d_->lines.push_back({spec.name, spec.y});
    addFrameMarker(d_->chart, specs, frame);
    readout_->setText(readout(int(frame)));
    d_->window->Render();
}

} // namespace mv::ui
