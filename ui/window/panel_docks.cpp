#include "ui/window/panel_docks.h"

#include "ui/panels/balls_panel.h"
#include "ui/panels/matrices_panel.h"
#include "ui/panels/octree_panel.h"
#include "ui/panels/parameters_panel.h"
#include "ui/panels/sets_panel.h"
#include "ui/panels/volume_plot.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>

namespace mv::ui {

namespace {

// Each panel scrolls inside its dock, so that the docks' minimum sizes do not add up past a laptop's or a
// projector's screen (they summed to 1500 x 1062).
QDockWidget* dock(QMainWindow& window, QWidget* panel, const QString& title, const char* name, Qt::DockWidgetArea area)
{
    auto* d = new QDockWidget(title, &window);
    d->setObjectName(name);
    panel->setObjectName(QString(name) + "Panel");
    auto* scroll = new QScrollArea(d);
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    d->setWidget(scroll);
    window.addDockWidget(area, d);
    return d;
}

} // namespace

PanelDocks createPanelDocks(QMainWindow& window)
{
    PanelDocks p;
    p.balls = new BallsPanel(&window);
    p.sets = new SetsPanel(&window);
    p.octree = new OctreePanel(&window);
    p.parameters = new ParametersPanel(&window);
    p.plot = new VolumePlot(&window);
    p.matrices = new MatricesPanel(&window);
    QDockWidget* balls = dock(window, p.balls, "Balls", "balls", Qt::RightDockWidgetArea);
    QDockWidget* sets = dock(window, p.sets, "Sets (components)", "components", Qt::RightDockWidgetArea);
    QDockWidget* parameters = dock(window, p.parameters, "Parameters", "parameters", Qt::LeftDockWidgetArea);
    QDockWidget* octree = dock(window, p.octree, "Octree", "octree", Qt::LeftDockWidgetArea);
    QDockWidget* plot = dock(window, p.plot, "Volume over time", "volume_plot", Qt::RightDockWidgetArea);
    QDockWidget* matrices = dock(window, p.matrices, "Matrices", "matrices", Qt::RightDockWidgetArea);
    window.splitDockWidget(balls, sets, Qt::Vertical);
    window.splitDockWidget(parameters, octree, Qt::Vertical);
    // After the splits, which would take a tab out again: the sets and the matrices share one place.
    window.tabifyDockWidget(sets, matrices);
    sets->raise();
    // The plot shares the balls' place, the tallest beside the view: a bottom strip left it 70 px on a laptop.
    window.tabifyDockWidget(balls, plot);
    plot->raise();
    p.docks = {balls, sets, matrices, parameters, octree, plot};
    return p;
}

void sizePanelDocks(QMainWindow& window)
{
    constexpr double kRightShare = 0.29, kLeftShare = 0.21;
    const auto dock = [&](const char* name) { return window.findChild<QDockWidget*>(name); };
    const int w = window.width(), h = window.height();
    window.resizeDocks({dock("balls"), dock("parameters")}, {int(kRightShare * w), int(kLeftShare * w)},
                       Qt::Horizontal);
    window.resizeDocks({dock("balls"), dock("components")}, {int(0.6 * h), int(0.22 * h)}, Qt::Vertical);
    window.resizeDocks({dock("parameters"), dock("octree")}, {int(0.35 * h), int(0.5 * h)}, Qt::Vertical);
}

} // namespace mv::ui
