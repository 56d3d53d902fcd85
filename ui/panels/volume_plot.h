#pragma once
#include "ui/frame/series_worker.h"

#include <QWidget>

#include <memory>

class QVTKOpenGLNativeWidget;

namespace mv::ui {

// Volume over time (a VTK chart): the target, the volume reached with the scene's preservation, and the
// volume without it; per set, the reached volume of the sets of the current frame, each followed over time
// by its smallest ball.
class VolumePlot : public QWidget {
    Q_OBJECT
public:
    explicit VolumePlot(QWidget* parent = nullptr);
    ~VolumePlot() override;

    void setSeries(std::shared_ptr<const FrameSeries> series);
    void setFrame(int frame);
    void clear();
    // The plotted values, for tests: one entry per line, name and y per frame.
    struct Line {
        std::string name;
        std::vector<double> y;
    };
    const std::vector<Line>& lines() const;

private:
    void rebuild();
    struct Internals;
    std::unique_ptr<Internals> d_;
    QVTKOpenGLNativeWidget* widget_;
};

} // namespace mv::ui
