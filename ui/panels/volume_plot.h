#pragma once
#include "ui/frame/series_worker.h"
#include "ui/panels/volume_plot_lines.h"

#include <QWidget>

#include <memory>

class QComboBox;
class QLabel;
class QVTKOpenGLNativeWidget;

namespace mv::ui {

// Volume over time (a VTK chart): the target drawn over the volume reached with the scene's preservation and
// the volume without it, or, in the drift view, each of those and each set's drift from its target in
// percent. A read-out under the chart gives the values at the frame under the mouse (the shown frame
// otherwise), and a line above it says when the frames are being computed again.
class VolumePlot : public QWidget {
    Q_OBJECT
public:
    explicit VolumePlot(QWidget* parent = nullptr);
    ~VolumePlot() override;

    void setSeries(std::shared_ptr<const FrameSeries> series);
    // The shown frame, and its sets as the sets panel numbers them (ball -> set), for the lines' names.
    void setFrame(int frame, const std::vector<uint32_t>& setOf = {});
    void setView(PlotView view);
    // The frames are being computed again (after an edit): the old lines are gone, and the progress shows.
    void computing(int done, int total);
    void clear();
    // The plotted values, for tests: one entry per line, in plotLines' order.
    struct Line {
        std::string name;
        std::vector<double> y;
    };
    const std::vector<Line>& lines() const;
    // The read-out's values at a frame, as the plot's read-out line writes them.
    QString readout(int frame) const;

private:
    void rebuild();
    void hover(int x);
    struct Internals;
    std::unique_ptr<Internals> d_;
    QComboBox* view_;
    QLabel* status_;
    QLabel* readout_;
    QVTKOpenGLNativeWidget* widget_;
};

} // namespace mv::ui
