#pragma once
#include <vector>

class QDockWidget;
class QMainWindow;

namespace mv::ui {

class BallsPanel;
class MatricesPanel;
class OctreePanel;
class ParametersPanel;
class SetsPanel;
class VolumePlot;

// The window's panels, each in a dock named like it (balls, matrices, parameters, octree, volume_plot; the
// sets' dock is named components): `metavol gui --raise NAME`, lecture mode and tests find them by those names,
// and saved window layouts by the docks' names.
struct PanelDocks {
    BallsPanel* balls = nullptr;
    SetsPanel* sets = nullptr;
    MatricesPanel* matrices = nullptr;
    ParametersPanel* parameters = nullptr;
    OctreePanel* octree = nullptr;
    VolumePlot* plot = nullptr;
    std::vector<QDockWidget*> docks; // in View menu order
};

// Makes the panels and lays their docks out around the central view: balls and sets on the right, parameters
// and octree on the left, the volume plot at the bottom.
PanelDocks createPanelDocks(QMainWindow& window);

// A first start's layout for the window's size: the panels share about half of the width and a sixth of
// the height, so the 3D view gets the most room on a laptop or a projector as on a large screen.
void sizePanelDocks(QMainWindow& window);

} // namespace mv::ui
