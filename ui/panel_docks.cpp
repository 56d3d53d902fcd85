#include "ui/panel_docks.h"

#include "ui/balls_panel.h"
#include "ui/components_panel.h"
#include "ui/matrices_panel.h"
#include "ui/octree_panel.h"
#include "ui/parameters_panel.h"
#include "ui/volume_plot.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>

namespace mv::ui {

namespace {

// Each panel scrolls inside its dock, so that the docks' minimum sizes do not add up past a laptop's or a
// projector's screen (they summed to 1500 x 1062).
QDockWidget* dock(QMainWindow& window, QWidget* panel, const QString& title, const char* name,
                  Qt::DockWidgetArea area)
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
    p.components = new ComponentsPanel(&window);
    p.octree = new OctreePanel(&window);
    p.parameters = new ParametersPanel(&window);
    p.plot = new VolumePlot(&window);
    p.matrices = new MatricesPanel(&window);
    QDockWidget* balls = dock(window, p.balls, "Balls", "balls", Qt::RightDockWidgetArea);
    QDockWidget* sets = dock(window, p.components, "Sets (components)", "components", Qt::RightDockWidgetArea);
    QDockWidget* parameters = dock(window, p.parameters, "Parameters", "parameters", Qt::LeftDockWidgetArea);
    QDockWidget* octree = dock(window, p.octree, "Octree", "octree", Qt::LeftDockWidgetArea);
    QDockWidget* plot = dock(window, p.plot, "Volume over time", "volume_plot", Qt::BottomDockWidgetArea);
    QDockWidget* matrices = dock(window, p.matrices, "Matrices", "matrices", Qt::RightDockWidgetArea);
    window.tabifyDockWidget(sets, matrices);
    sets->raise();
    window.splitDockWidget(balls, sets, Qt::Vertical);
    window.splitDockWidget(parameters, octree, Qt::Vertical);
    window.resizeDocks({balls, parameters}, {430, 330}, Qt::Horizontal);
    window.resizeDocks({balls, sets}, {620, 200}, Qt::Vertical);
    window.resizeDocks({parameters, octree}, {260, 520}, Qt::Vertical);
    window.resizeDocks({plot}, {230}, Qt::Vertical);
    p.docks = {balls, sets, matrices, parameters, octree, plot};
    return p;
}

} // namespace mv::ui
