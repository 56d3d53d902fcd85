#pragma once
#include "ui/frame/series_worker.h"
#include "ui/view/palette.h"

#include <string>
#include <vector>

namespace mv::ui {

// What the volume plot shows: the volumes themselves, or each line's relative drift from its target in percent.
enum class PlotView { Volume, Drift };

// One line of the plot: its legend name and value per frame, and how it is drawn.
struct PlotLine {
    std::string name;
    std::vector<double> y;
    Rgb colour{};
    float width = 2.0f;
    int style = 0; // vtkPen's line type
    bool target = false;
};

// The lines for a series: the target, the volume reached with the scene's preservation and the volume without
// it, in that order; in the drift view also each set of the shown frame (up to six), named and coloured as the
// sets panel does (setOf: ball -> the panel's set), followed through the frames by its smallest ball. The
// volume view leaves the sets out: their volumes share no scale with the totals.
std::vector<PlotLine> plotLines(const FrameSeries& series, size_t frame, const std::vector<uint32_t>& setOf,
                                PlotView view);

} // namespace mv::ui
